#pragma once
// The navigator's people stage (internal): who is around this tick (the leg detector and tracker on the
// scan, or the caller's people), their emotions (the emotion source), the zone the robot keeps from each
// (planned, less any deliberate shrink), whether they walk, and their predicted zones for the local planner.

#include <memory>
#include <optional>
#include <vector>

#include "emonav/core/laser_scan.hpp"
#include "emonav/nav/navigator_params.hpp"
#include "emonav/nav/navigator_types.hpp"
#include "emonav/perception/leg_detector.hpp"
#include "emonav/perception/people_tracker.hpp"
#include "emonav/planning/moving_zone.hpp"
#include "emonav/proxemics/emotion_source.hpp"
#include "emonav/proxemics/policy.hpp"

namespace emonav::nav::detail {

/// One per navigator; buffers reserved once. Not thread-safe.
class PeopleStage {
public:
    /// `params` must outlive the stage (the navigator's own copy).
    PeopleStage(const NavigatorParams& params, std::optional<perception::RandomForest> forest);

    void set_emotion_source(std::unique_ptr<proxemics::EmotionSource> source) { emotions_ = std::move(source); }
    bool has_detector() const { return detector_.has_value(); }

    /// The people of this tick: `external` when given, else the detector + tracker on `scan` (null: no new
    /// scan, the tracker is not updated and last tick's people stay). Then annotation, radii, walkers and
    /// predictions. The caller validates the external people first.
    void update(double t, const core::LaserScan* scan, const core::Pose2& sensor,
                const std::vector<proxemics::Person>* external);

    const std::vector<PlannedPerson>& people() const { return planned_; }
    /// Predicted zones, one per person (same order), with the effective radii.
    const std::vector<planning::MovingZone>& zones() const { return zones_; }
    /// Per beam of the last scan: 1 when its return lies on a perceived person (within their body radius
    /// plus a leg's stride of their centre), for the obstacle layers to clear but not mark (people are the
    /// social layer's); empty before the first scan.
    const std::vector<std::uint8_t>& person_beams() const { return person_beams_; }
    /// Standing people and their effective radii, for the social layers.
    const std::vector<proxemics::Person>& standing() const { return standing_; }
    const std::vector<double>& standing_radii() const { return standing_radii_; }

    /// The physical-safety distance no zone is shrunk below [m]: robot + body radius + safety_margin.
    double shrink_floor() const { return floor_; }
    /// Shrinks the zone of person `id` by one step (never below the floor); returns false when it is already
    /// at the floor or the person is not in view. Takes effect at the next update().
    bool shrink(int id);
    /// Whether person `id`'s effective zone can still shrink.
    bool can_shrink(int id) const;
    /// Restores person `id`'s full zone.
    void restore(int id);
    /// The deliberate shrink of person `id` [m] (0 when none).
    double shrink_of(int id) const;
    /// Whether any zone is shrunk.
    bool any_shrunk() const { return !shrinks_.empty(); }
    /// A deliberate shrink of one person's zone.
    struct Shrink {
        int id = -1;
        double metres = 0.0;     ///< [m] taken off the planned radius
        double last_seen = 0.0;  ///< [s] the person was last in view
    };
    /// The shrinks in force (for the restore rule).
    const std::vector<Shrink>& shrinks() const { return shrinks_; }
    /// The person with `id` this tick, or null.
    const PlannedPerson* find(int id) const;

private:
    void annotate_and_predict(double t);
    /// With the detector: remembers the people of the last tick whose tracks ended, forgets those out of
    /// time, seen through by `scan` or tracked again, and appends the rest to this tick's people.
    void recall_remembered(double t, const core::LaserScan& scan, const core::Pose2& sensor);
    /// Whether `scan` has a beam towards `p` that reaches past a body there (no return, or one beyond).
    bool seen_through(const core::Vec2& p, const core::LaserScan& scan, const core::Pose2& sensor) const;
    void mark_person_beams(const core::LaserScan& scan, const core::Pose2& sensor);
    Shrink* find_shrink(int id);
    bool was_walker(int id) const;

    const NavigatorParams& params_;
    proxemics::ProxemicsPolicy policy_;
    double floor_ = 0.0;
    std::optional<perception::LegDetector> detector_;
    perception::PeopleTracker tracker_;
    std::unique_ptr<proxemics::EmotionSource> emotions_;
    std::vector<proxemics::Person> people_;  // this tick's people (annotated)
    std::vector<PlannedPerson> planned_;
    std::vector<planning::MovingZone> zones_;
    std::vector<proxemics::Person> standing_;
    std::vector<double> standing_radii_;
    std::vector<Shrink> shrinks_;
    std::vector<int> walkers_, walkers_next_;  // ids classified as walkers (hysteresis)
    std::vector<std::uint8_t> person_beams_;
    /// A person out of the tracker: standing, kept where they stood (NavigatorParams::people_memory); a
    /// walker, walking on at their last velocity (NavigatorParams::walker_memory).
    struct Remembered {
        proxemics::Person person;                      ///< as last tracked; position: where they are believed now
        core::Vec2 last_seen_at = core::Vec2::Zero();  ///< [m] their position when the track ended
        bool walker = false;
        double since = 0.0;  ///< [s] when the track ended
    };
    std::vector<Remembered> remembered_;
};

}  // namespace emonav::nav::detail

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/nav/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/nav/impl/people_stage.hpp"
#endif
