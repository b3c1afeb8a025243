#pragma once
/// \file
/// PeopleTracker: pairs leg candidates into people and tracks them with a constant-velocity Kalman filter,
/// gated global-nearest-neighbour association (Hungarian method), and a birth/confirmation/deletion life
/// cycle. Outputs proxemics::Person (header-only dependency on emonav/proxemics/person.hpp).

#include <Eigen/Core>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/perception/detail/hungarian.hpp"
#include "emonav/perception/leg_detector.hpp"
#include "emonav/proxemics/person.hpp"

namespace emonav::perception {

/// Tracker parameters. Sources: leg_tracker = angusleigh/leg_tracker joint_leg_tracker.py; leg_detector =
/// wg-perception/people leg_detector; emonav = chosen here (docs/perception.md explains each).
struct PeopleTrackerParams {
    /// [probability] leg candidates below are ignored; emonav 0.5 for legs from an uncalibrated
    /// classifier. With a LegDetector set it to LegDetector::threshold(), the model's threshold chosen on
    /// held-out recordings (the simulator's loop and `emonav legs track` do).
    double min_leg_probability = 0.5;
    /// [m] two legs farther apart are never one person; leg_tracker `max_leg_pairing_dist` 0.8.
    double max_leg_pairing_distance = 0.8;
    /// [m] std of the person position measured as the midpoint of two legs; leg_tracker R = 0.1^2.
    double measurement_std = 0.1;
    /// [m] extra std when only one leg is seen (the leg is off the person's centre); emonav 0.15.
    double single_leg_std = 0.15;
    /// [m] std added to the predicted covariance for gating; leg_tracker var_obs = (0.1 + 0.4)^2 -> 0.5.
    double association_std = 0.5;
    /// [Mahalanobis] gate on the leg-to-person distance; emonav sqrt(chi2_2(0.9)) = 2.146.
    double gate = 2.146;
    /// [m/s^2] std of the white-noise acceleration of the constant-velocity model; emonav 1.5.
    double acceleration_std = 1.5;
    /// [m/s] initial velocity std of a new track (velocity starts at 0); leg_tracker P0 = 0.5 -> ~0.7.
    double initial_velocity_std = 0.7;
    /// [updates] a track is reported once it has been updated this many times; emonav 3.
    int confirm_hits = 3;
    /// [s] a track not updated for longer is deleted; leg_detector `no_observation_timeout` 0.5, emonav 0.8.
    double max_missed_time = 0.8;
    /// [m] a track whose position std exceeds this is deleted; leg_tracker `max_std` 0.9.
    double max_position_std = 0.9;
    /// [m] no new track is born within this distance of an existing one; emonav 0.4.
    double birth_exclusion_radius = 0.4;
    /// When true, a single unpaired leg with probability >= single_leg_birth_probability starts a track.
    bool single_leg_birth = false;
    /// [probability] see single_leg_birth; emonav 0.8.
    double single_leg_birth_probability = 0.8;
    /// [1] confidence c <- (1 - a) c + a p per update (p = mean leg probability); leg_tracker a = 0.05.
    double confidence_rate = 0.05;
    /// [legs] at most this many usable legs (probability >= min_leg_probability) are used per update, in
    /// the order given (beam order from LegDetector); the rest are ignored and counted in dropped_legs().
    /// Births pair legs greedily (cubic in the legs), so this bounds the update time on pathological scans
    /// (a fuzzed 262144-beam scan gave 80 000 candidates); emonav 256, far above the legs a 2D laser sees.
    /// >= 2.
    int max_legs = 256;

    /// Throws emonav::Error naming PeopleTrackerParams, the field and the value when out of range.
    void validate() const;
};

/// One tracked person (internal state, exposed for inspection).
struct PersonTrack {
    int id = 0;                                       ///< unique, increasing from 0
    Eigen::Vector4d state = Eigen::Vector4d::Zero();  ///< x [m], y [m], vx [m/s], vy [m/s]
    Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity();
    int hits = 0;              ///< updates received (birth counts as 1)
    double last_update = 0.0;  ///< [s] time of the last update
    double confidence = 0.0;   ///< [0, 1] filtered leg probability
    int legs = 0;              ///< legs associated in the last update (0, 1, 2)
    bool confirmed = false;    ///< hits >= confirm_hits at some point
};

/// Tracks people from leg candidates given in a fixed frame (transform them with the robot pose first,
/// e.g. LegDetector::detect(scan, sensor_pose_in_map)). Not thread-safe. No allocation per update once the
/// buffers have grown to the largest number of legs and tracks.
class PeopleTracker {
public:
    /// Throws emonav::Error when `params` are invalid.
    explicit PeopleTracker(const PeopleTrackerParams& params = {});

    /// Predicts all tracks to time `t` [s], associates the legs, updates, deletes and creates tracks, and
    /// returns the confirmed people (id, position, velocity, track_confidence; emotion unknown), in the
    /// frame of the legs. The reference stays valid until the next call. Throws emonav::Error when `t` is
    /// not finite or earlier than the previous call, or when a leg position or probability is not finite.
    const std::vector<proxemics::Person>& update(const std::vector<LegCandidate>& legs, double t);

    /// All live tracks, confirmed or not.
    const std::vector<PersonTrack>& tracks() const { return tracks_; }
    /// The people of the last update.
    const std::vector<proxemics::Person>& people() const { return people_; }
    /// Usable legs of the last update ignored because of PeopleTrackerParams::max_legs (0 normally).
    std::size_t dropped_legs() const { return dropped_legs_; }
    /// Drops all tracks (ids keep increasing).
    void reset();
    const PeopleTrackerParams& params() const { return params_; }

private:
    // The stages of update(), in order.
    /// Throws on a non-finite or earlier `t`, or a non-finite leg; reads started_, last_time_, changes nothing.
    void validate_update(const std::vector<LegCandidate>& legs, double t) const;
    /// Kalman prediction of one track over `dt` (constant velocity, white-noise acceleration).
    void predict(PersonTrack& track, double dt) const;
    /// Writes legs_ (the usable legs, at most max_legs) and dropped_legs_ (the usable ones beyond that).
    void select_legs(const std::vector<LegCandidate>& legs);
    /// Gated GNN of legs_ to tracks_ (two slots per track): writes cost_, assignment_, leg_track_,
    /// track_leg_a_ and track_leg_b_.
    void associate(const std::vector<LegCandidate>& legs);
    /// Corrects each track with its one or two legs (keeps the nearer of two legs too far apart, freeing
    /// the other in leg_track_); writes the tracks' state, confidence, legs, hits and confirmation.
    void correct_assigned(const std::vector<LegCandidate>& legs, double t);
    /// Erases from tracks_ those unseen for max_missed_time or with a position std above max_position_std.
    void drop_lost(double t);
    /// Births from the unassigned legs paired greedily, closest pair first; marks the used legs -2 in
    /// leg_track_ and appends to tracks_.
    void birth_from_pairs(const std::vector<LegCandidate>& legs, double t);
    /// Births from the still unassigned single legs of high probability (single_leg_birth); as above.
    void birth_from_single_legs(const std::vector<LegCandidate>& legs, double t);
    /// Writes people_ from the confirmed tracks.
    void publish_people();

    // Helpers of the stages.
    /// Kalman correction of one track with position measurement `z` of standard deviation `std`.
    void correct(PersonTrack& track, const core::Vec2& z, double std) const;
    /// True when no track lies within birth_exclusion_radius of `p`.
    bool far_from_tracks(const core::Vec2& p) const;
    /// Appends a new track at `p` (at rest, id next_id_++) seen at `t` with confidence `probability`.
    void birth(const core::Vec2& p, double probability, double t);

    PeopleTrackerParams params_;
    std::vector<PersonTrack> tracks_;
    std::vector<proxemics::Person> people_;
    int next_id_ = 0;
    std::size_t dropped_legs_ = 0;
    double last_time_ = 0.0;
    bool started_ = false;
    // scratch
    std::vector<int> legs_;     // indices of usable legs
    std::vector<double> cost_;  // (2 tracks) x legs
    std::vector<int> assignment_;
    std::vector<int> leg_track_;  // per usable leg: track index or -1
    std::vector<int> track_leg_a_, track_leg_b_;
    detail::Hungarian hungarian_;
};

}  // namespace emonav::perception

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/perception/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/perception/impl/people_tracker.hpp"
#endif
