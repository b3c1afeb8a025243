#pragma once
/// \file
/// The simulated world: Box2D bodies for walls, furniture, Pepper and pedestrians, a fixed physics step
/// under the control period, and an exact ray-cast laser. Box2D stays behind a pimpl: including this
/// header needs no Box2D headers.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/core/laser_scan.hpp"
#include "emonav/costmap/costmap2d.hpp"
#include "emonav/proxemics/person.hpp"
#include "emonav/sim/scenario.hpp"

namespace emonav::sim {

/// Ground truth of one pedestrian after a step.
struct PersonState {
    int id = 0;
    core::Vec2 position = core::Vec2::Zero();                                ///< [m] body centre, world frame
    core::Vec2 velocity = core::Vec2::Zero();                                ///< [m/s] world frame
    double yaw = 0.0;                                                        ///< [rad] facing direction
    std::array<core::Vec2, 2> legs{core::Vec2::Zero(), core::Vec2::Zero()};  ///< [m] leg centres (left, right)
    double leg_radius = 0.06;                                                ///< [m]
    Clothing clothing = Clothing::none;  ///< what the laser sees at leg height (LegParams::clothing)
    double skirt_radius = 0.0;           ///< [m] radius of the skirt circle about the legs' midpoint
    proxemics::Emotion emotion = proxemics::Emotion::neutral;  ///< true emotion
    bool emotion_known = true;
    proxemics::AgeGroup age = proxemics::AgeGroup::adult;

    /// As a proxemics::Person with the TRUE emotion (what the metrics judge against).
    proxemics::Person as_person() const;
};

/// The robot's contacts with other bodies, split by fault. A contact onset is the robot's (robot-caused) when
/// at onset the robot's velocity, or its command, towards the other body (along the contact normal) exceeds
/// kRobotCausedSpeed; otherwise the other body came into the robot (a walker ignoring it). Re-touches of
/// the same pair within kEncounterGap of the previous contact's end are one encounter.
struct ContactStats {
    static constexpr double kRobotCausedSpeed = 0.05;  ///< [m/s]
    static constexpr double kEncounterGap = 1.0;       ///< [s]
    int onsets = 0;                   ///< every contact onset (robot vs anything); = robot_caused + other
    int robot_caused = 0;             ///< onsets the robot caused
    int other = 0;                    ///< onsets the other body caused
    int robot_caused_people = 0;      ///< of robot_caused: with a person
    int encounters = 0;               ///< distinct encounters
    int robot_caused_encounters = 0;  ///< encounters with at least one robot-caused onset
};

/// One contact onset of the robot with another body.
struct ContactEvent {
    double t = 0.0;                         ///< [s] simulated time of the onset
    bool with_person = false;               ///< the other body is a person (else a wall, box or furniture)
    int person = -1;                        ///< the person's index (scenario order) when with_person
    bool robot_caused = false;              ///< see ContactStats
    double robot_speed_toward = 0.0;        ///< [m/s] the robot's velocity towards the other body at onset
    double command_speed_toward = 0.0;      ///< [m/s] the robot's command towards the other body at onset
    core::Vec2 where = core::Vec2::Zero();  ///< [m] the robot's position at onset
};

/// Per-beam ground-truth label of a scan, in the shared CSV's convention: 1 = the beam hit a leg,
/// 0 = it hit anything else, -1 = no valid return.
using BeamLabels = std::vector<std::int8_t>;

/// One Box2D world built from a Scenario. step() advances one control period; laser_scan() casts the
/// laser at the current state. Deterministic: the same scenario (and seed) and the same commands give
/// bit-identical states. Not thread-safe; separate World objects are independent.
class World {
public:
    /// Builds the world. Throws emonav::Error when the scenario is invalid (Scenario::validate).
    explicit World(const Scenario& scenario);
    ~World();
    World(World&&) noexcept;
    World& operator=(World&&) noexcept;
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    /// Advances one control period (1 / control_rate s) in physics_substeps fixed steps. `cmd` is Pepper's
    /// body-frame command; velocity and acceleration limits (PepperParams) are applied per substep.
    /// Throws emonav::Error when cmd is not finite (the state is then unchanged).
    void step(const core::Twist2& cmd);

    /// Casts the laser at the robot's current pose into `scan` (resized; header fields set) and, when
    /// `labels` is not null, the per-beam labels. Ranges: +inf = no return within range_max, NaN = dropout
    /// or blank beam, -inf = below range_min. Noise and dropouts draw from the world's seeded generator.
    /// No allocation once scan and labels have the right size.
    void laser_scan(core::LaserScan& scan, BeamLabels* labels = nullptr);
    /// True when a new scan is due at the current time (the laser's rate may be below the control rate).
    bool scan_due() const;

    double time() const;  ///< [s] simulated time since the start
    const Scenario& scenario() const;
    core::Pose2 robot_pose() const;                  ///< [m, rad] ground truth
    core::Twist2 robot_velocity() const;             ///< [m/s, rad/s] body frame, after the limits
    core::Pose2 odom_pose() const;                   ///< [m, rad] odometry (ground truth when noise is 0)
    const std::vector<PersonState>& people() const;  ///< ground truth, in scenario order

    /// Number of contact onsets between the robot and any other body (walls, furniture, people).
    int collisions() const;
    /// The contacts split by fault (see ContactStats).
    const ContactStats& contacts() const;
    /// Every contact onset so far, in time order.
    const std::vector<ContactEvent>& contact_events() const;
    /// True while the robot touches another body.
    bool in_contact() const;
    /// Distance from the robot's centre to the nearest wall/obstacle/furniture outline [m] (exact).
    double robot_static_clearance() const;

    /// A 64-bit FNV-1a hash over the bit patterns of every body's position, angle and velocity and the
    /// time: equal hashes across runs mean bit-identical trajectories.
    std::uint64_t state_hash() const;

    /// [m] Every static outline, as closed polygons in the map frame: the bounds' walls, the map's boxes,
    /// obstacles and furniture footprints (what the bodies collide with).
    const std::vector<std::vector<core::Vec2>>& static_outlines() const;

    /// The static world (walls, obstacles, furniture footprints) rasterised at the scenario's
    /// map_resolution: lethal where a cell's centre lies inside an outline, free elsewhere.
    costmap::Costmap2D static_map() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace emonav::sim
