// Each physical constant has one home; every default that repeats it must agree with it.
#include <catch2/catch.hpp>

#include "emonav/core/footprint.hpp"
#include "emonav/costmap/navigation_costmaps.hpp"
#include "emonav/metrics/human_state.hpp"
#include "emonav/metrics/physical_safety.hpp"
#include "emonav/nav/navigator_params.hpp"
#include "emonav/nav/safety_check.hpp"
#include "emonav/planning/dwa_params.hpp"
#include "emonav/proxemics/policy.hpp"
#include "emonav/report/figures.hpp"
#include "emonav/report/replay.hpp"
#include "emonav/sim/body_params.hpp"
#include "emonav/sim/runner.hpp"
#include "emonav/sim/scenario.hpp"

namespace en = emonav;
using en::proxemics::AgeGroup;
using en::proxemics::Emotion;

TEST_CASE("constants: the emotion radii of planning and of the metrics are the paper's, from one home") {
    CHECK(en::proxemics::kHappyZoneRadius == 0.5);
    CHECK(en::proxemics::kNeutralZoneRadius == 1.0);
    CHECK(en::proxemics::kAngryZoneRadius == 1.5);
    const en::proxemics::ProxemicsParams planning;
    const en::metrics::PersonalDistanceTable truth;
    CHECK(planning.happy_radius == truth.happy);
    CHECK(planning.neutral_radius == truth.neutral);
    CHECK(planning.angry_radius == truth.angry);
    CHECK(truth.unknown == planning.neutral_radius);  // unknown plans, and is judged, as neutral
    CHECK(truth.lookup(Emotion::angry, AgeGroup::adult) == planning.angry_radius);
    CHECK(en::metrics::HumanState{}.personal_distance == planning.neutral_radius);
    CHECK(en::report::ReplayPerson{}.true_radius == planning.neutral_radius);
}

TEST_CASE("constants: every default robot radius is Pepper's, core::kPepperRadius") {
    const double r = en::core::kPepperRadius;
    CHECK(en::core::Footprint::pepper().circumscribed_radius() == r);
    CHECK(en::nav::NavigatorParams{}.footprint.circumscribed_radius() == r);
    CHECK(en::costmap::GlobalCostmapParams{}.footprint.circumscribed_radius() == r);
    CHECK(en::planning::DwaParams{}.footprint.circumscribed_radius() == r);
    CHECK(en::proxemics::ProxemicsParams{}.robot_radius == r);
    CHECK(en::metrics::RobotBodyParams{}.radius == r);
    CHECK(en::nav::SafetyLimits{}.robot_radius == r);
    CHECK(en::sim::PepperParams{}.radius == r);
    CHECK(en::sim::RunResult{}.robot_radius == r);
    CHECK(en::report::PathsFigureInput{}.robot_radius == r);
    CHECK(en::report::ReplayData{}.robot_radius == r);
}

TEST_CASE("constants: every default body radius is metrics::BodyRadiusTable's") {
    const en::metrics::BodyRadiusTable table;
    CHECK(en::metrics::HumanState{}.body_radius == table.adult);
    CHECK(en::report::ReplayPerson{}.body_radius == table.adult);
    CHECK(en::sim::LegParams{}.body_radius == table.adult);
    CHECK(en::sim::LegParams::for_age(AgeGroup::adult).body_radius == table.adult);
    CHECK(en::sim::LegParams::for_age(AgeGroup::child).body_radius == table.child);
    CHECK(en::sim::LegParams::for_age(AgeGroup::elderly).body_radius == table.elderly);
    CHECK(en::sim::PersonSpec{}.body.body_radius == table.adult);
    // The proxemic floor's body radius is a different quantity (half an adult's shoulder breadth, chosen
    // so that robot + body = the happy radius; proxemics/policy.hpp), and it must keep that relation.
    const en::proxemics::ProxemicsParams planning;
    CHECK(planning.robot_radius + planning.body_radius == Approx(planning.happy_radius));
}
