// CLEAR MOT: per-frame correspondence keeping, assignment, and the counts of clear_mot.hpp.
#include "emonav/perception/clear_mot.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "emonav/perception/detail/hungarian.hpp"

namespace emonav::perception {

void ClearMotParams::validate() const {
    require(std::isfinite(match_distance) && match_distance > 0.0, "ClearMotParams", "match_distance", match_distance,
            "must be finite and > 0 [m]");
    require(std::isfinite(stamp_tolerance) && stamp_tolerance >= 0.0, "ClearMotParams", "stamp_tolerance",
            stamp_tolerance, "must be finite and >= 0 [s]");
}

namespace {

constexpr double kForbidden = 1e12;  // assignment cost of a pair beyond the match distance

/// Rows [begin, end) of a stamp-sorted table sharing one stamp.
struct Span {
    std::size_t begin = 0, end = 0;
};

template <typename Row>
std::vector<Span> spans_by_stamp(const std::vector<Row>& rows) {
    std::vector<Span> out;
    for (std::size_t i = 0; i < rows.size();) {
        std::size_t j = i;
        while (j < rows.size() && rows[j].stamp == rows[i].stamp) ++j;
        out.push_back({i, j});
        i = j;
    }
    return out;
}

/// Per-person state across frames.
struct PersonProgress {
    PersonMotScore score;
    int last_track = -1;  // track of the last match, -1 before the first
    bool in_gap = false;  // missed since the last match: a fragmentation once a later match closes the gap
};

/// Throws when an id appears twice among rows [span.begin, span.end).
template <typename Row, typename Id>
void require_unique_ids(const std::vector<Row>& rows, const Span& span, Id id, const char* what) {
    for (std::size_t a = span.begin; a < span.end; ++a)
        for (std::size_t b = a + 1; b < span.end; ++b)
            require(id(rows[a]) != id(rows[b]), "evaluate_clear_mot", what, id(rows[a]),
                    "appears twice at stamp " + std::to_string(rows[a].stamp));
}

}  // namespace

ClearMotResult evaluate_clear_mot(const std::vector<TrackRow>& tracks_in, const std::vector<TruthRow>& truth_in,
                                  const ClearMotParams& params) {
    params.validate();
    require(!truth_in.empty(), "evaluate_clear_mot", "truth rows", 0, "MOTA is undefined without annotated people");
    auto by_stamp = [](const auto& a, const auto& b) { return a.stamp < b.stamp; };
    std::vector<TrackRow> tracks = tracks_in;
    std::vector<TruthRow> truth = truth_in;
    std::stable_sort(tracks.begin(), tracks.end(), by_stamp);
    std::stable_sort(truth.begin(), truth.end(), by_stamp);
    const std::vector<Span> track_frames = spans_by_stamp(tracks);
    const std::vector<Span> truth_frames = spans_by_stamp(truth);

    ClearMotResult r;
    std::map<int, PersonProgress> people;
    double distance_sum = 0.0;
    detail::Hungarian hungarian;
    std::vector<double> cost;
    std::vector<int> assignment;
    std::vector<int> person_of_row;  // per truth row of the frame: its track row index, or -1
    std::vector<char> track_taken;

    std::size_t tf = 0;  // first track frame not before the current truth stamp minus the tolerance
    for (const Span& frame : truth_frames) {
        const double t = truth[frame.begin].stamp;
        ++r.frames;
        // The hypotheses: the track frame nearest to t within the tolerance.
        while (tf < track_frames.size() && tracks[track_frames[tf].begin].stamp < t - params.stamp_tolerance) ++tf;
        Span hyp{0, 0};
        double best = params.stamp_tolerance;
        for (std::size_t k = tf; k < track_frames.size(); ++k) {
            const double dt = std::abs(tracks[track_frames[k].begin].stamp - t);
            if (tracks[track_frames[k].begin].stamp > t + params.stamp_tolerance) break;
            if (dt <= best) {
                best = dt;
                hyp = track_frames[k];
            }
        }
        require_unique_ids(
            truth, frame, [](const TruthRow& row) { return row.person_id; }, "person_id");
        require_unique_ids(
            tracks, hyp, [](const TrackRow& row) { return row.track_id; }, "track_id");
        const std::size_t n_truth = frame.end - frame.begin, n_hyp = hyp.end - hyp.begin;
        person_of_row.assign(n_truth, -1);
        track_taken.assign(n_hyp, 0);
        auto dist = [&](std::size_t i, std::size_t j) {
            return (truth[frame.begin + i].position - tracks[hyp.begin + j].position).norm();
        };

        // 1. Keep last correspondences that still hold.
        for (std::size_t i = 0; i < n_truth; ++i) {
            PersonProgress& ps = people[truth[frame.begin + i].person_id];
            if (ps.last_track < 0) continue;
            for (std::size_t j = 0; j < n_hyp; ++j)
                if (!track_taken[j] && tracks[hyp.begin + j].track_id == ps.last_track &&
                    dist(i, j) <= params.match_distance) {
                    person_of_row[i] = static_cast<int>(j);
                    track_taken[j] = 1;
                    break;
                }
        }
        // 2. Assign the rest: as many pairs within the match distance as possible, least total distance.
        std::vector<std::size_t> free_rows, free_cols;
        for (std::size_t i = 0; i < n_truth; ++i)
            if (person_of_row[i] < 0) free_rows.push_back(i);
        for (std::size_t j = 0; j < n_hyp; ++j)
            if (!track_taken[j]) free_cols.push_back(j);
        cost.assign(free_rows.size() * free_cols.size(), kForbidden);
        for (std::size_t a = 0; a < free_rows.size(); ++a)
            for (std::size_t b = 0; b < free_cols.size(); ++b) {
                const double d = dist(free_rows[a], free_cols[b]);
                if (d <= params.match_distance) cost[a * free_cols.size() + b] = d;
            }
        hungarian.solve(cost, free_rows.size(), free_cols.size(), assignment);
        for (std::size_t a = 0; a < free_rows.size(); ++a) {
            const int b = assignment[a];
            if (b < 0 || cost[a * free_cols.size() + static_cast<std::size_t>(b)] >= kForbidden) continue;
            const std::size_t i = free_rows[a], j = free_cols[static_cast<std::size_t>(b)];
            PersonProgress& ps = people[truth[frame.begin + i].person_id];
            if (ps.last_track >= 0 && ps.last_track != tracks[hyp.begin + j].track_id) {
                ++ps.score.id_switches;
                ++r.id_switches;
            }
            person_of_row[i] = static_cast<int>(j);
            track_taken[j] = 1;
        }

        // 3. Count.
        r.truths += n_truth;
        for (std::size_t i = 0; i < n_truth; ++i) {
            PersonProgress& ps = people[truth[frame.begin + i].person_id];
            ps.score.person_id = truth[frame.begin + i].person_id;
            ++ps.score.frames;
            if (person_of_row[i] < 0) {
                ++r.misses;
                if (ps.last_track >= 0) ps.in_gap = true;
                continue;
            }
            const std::size_t j = static_cast<std::size_t>(person_of_row[i]);
            const int id = tracks[hyp.begin + j].track_id;
            ++r.matches;
            ++ps.score.matched;
            distance_sum += dist(i, j);
            if (ps.in_gap) {
                ++ps.score.fragmentations;
                ++r.fragmentations;
                ps.in_gap = false;
            }
            if (std::find(ps.score.track_ids.begin(), ps.score.track_ids.end(), id) == ps.score.track_ids.end())
                ps.score.track_ids.push_back(id);
            ps.last_track = id;
        }
        for (std::size_t j = 0; j < n_hyp; ++j)
            if (!track_taken[j]) ++r.false_positives;
    }
    r.mota = 1.0 - static_cast<double>(r.misses + r.false_positives + r.id_switches) / static_cast<double>(r.truths);
    if (r.matches > 0) r.motp = distance_sum / static_cast<double>(r.matches);
    for (auto& [id, ps] : people) r.people.push_back(ps.score);
    return r;
}

}  // namespace emonav::perception
