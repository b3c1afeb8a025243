#pragma once
/// \file
/// CLEAR MOT scores of people tracks against annotated people (Bernardin and Stiefelhagen, "Evaluating
/// Multiple Object Tracking Performance: The CLEAR MOT Metrics", EURASIP JIVP 2008), with the frame
/// procedure of py-motmetrics and its fragmentation count. Formulas in docs/perception.md.
/// Compiled: link emonav::emonav.

#include <cstddef>
#include <optional>
#include <vector>

#include "emonav/perception/tracking_csv.hpp"

namespace emonav::perception {

/// Parameters of the scorer.
struct ClearMotParams {
    /// [m] a track and a person are a possible match when their distance is <= this; `legs mot` default
    /// 0.5 (the leg_tracker paper's benchmarks use 0.75). > 0.
    double match_distance = 0.5;
    /// [s] the tracks of a scored stamp are the track rows of the nearest track stamp within this of it;
    /// emonav 0.001 (a fraction of any laser's scan period). >= 0.
    double stamp_tolerance = 0.001;

    /// Throws emonav::Error naming ClearMotParams, the field and the value when out of range.
    void validate() const;
};

/// Scores of one annotated person (a ground-truth track) over the scored stamps where it appears.
struct PersonMotScore {
    int person_id = 0;
    std::size_t frames = 0;          ///< stamps where the person is annotated
    std::size_t matched = 0;         ///< of which matched to a track
    std::size_t fragmentations = 0;  ///< matched -> missed transitions between its first and last match
    std::size_t id_switches = 0;     ///< matches to a track other than its previous match's
    std::vector<int> track_ids;      ///< tracks it was matched to, in order of first match
};

/// CLEAR MOT over all scored stamps.
struct ClearMotResult {
    std::size_t frames = 0;              ///< scored stamps: the distinct stamps of the truth
    std::size_t truths = 0;              ///< annotated people summed over the frames (the MOTA denominator)
    std::size_t matches = 0;             ///< (person, track) correspondences summed over the frames
    std::size_t misses = 0;              ///< annotated people without a track
    std::size_t false_positives = 0;     ///< tracks at scored stamps without a person
    std::size_t id_switches = 0;         ///< sum over the people
    std::size_t fragmentations = 0;      ///< sum over the people
    double mota = 0.0;                   ///< 1 - (misses + false_positives + id_switches) / truths, <= 1
    std::optional<double> motp;          ///< [m] mean distance of the matches; empty when there is none
    std::vector<PersonMotScore> people;  ///< by person_id
};

/// Scores `tracks` against `truth`. Only the truth's stamps are scored (truth may cover some scans only);
/// track rows at other stamps are ignored. Per frame: a person keeps the track it was last matched to
/// when that track is present and within match_distance; the remaining people and tracks are matched by
/// a minimum-total-distance assignment among pairs within match_distance (as many pairs as possible);
/// a match to a track other than the person's last one is an identity switch. Throws emonav::Error when
/// `truth` is empty (MOTA is undefined) or `params` are invalid. Deterministic; allocates its results.
ClearMotResult evaluate_clear_mot(const std::vector<TrackRow>& tracks, const std::vector<TruthRow>& truth,
                                  const ClearMotParams& params = {});

}  // namespace emonav::perception
