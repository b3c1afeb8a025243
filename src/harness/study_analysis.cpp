// The statistics of a study: cells per emotion and condition, paired comparisons against blind.
#include "emonav_harness/study_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "emonav/metrics/statistics.hpp"

namespace emonav::sim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool same_condition(const StudyCondition& a, StudyConditionKind kind, double accuracy) {
    return a.kind == kind && (kind != StudyConditionKind::noisy || a.accuracy == accuracy);
}

// Output order of conditions: aware, blind, then noisy by decreasing accuracy.
bool condition_before(const StudyCondition& a, const StudyCondition& b) {
    if (a.kind != b.kind) return static_cast<int>(a.kind) < static_cast<int>(b.kind);
    return a.accuracy > b.accuracy;
}

double mean(const std::vector<double>& v) {
    if (v.empty()) return kNaN;
    double s = 0.0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
}

StudyCell make_cell(const StudyCondition& c, const std::vector<const StudyRow*>& rows) {
    StudyCell cell;
    cell.condition = c;
    std::vector<double> path, time;
    double sii = 0.0;
    int viol = 0, phys = 0, coll = 0, goal = 0;
    long coll_sum = 0;
    for (const StudyRow* r : rows) {
        if (!r) continue;
        ++cell.episodes;
        viol += r->violation;
        phys += r->phys_violation;
        coll += r->collisions > 0;
        coll_sum += r->collisions;
        goal += r->reached_goal;
        sii += r->max_sii;
        if (r->reached_goal) {
            path.push_back(r->path_length_m);
            time.push_back(r->time_s);
        }
    }
    if (cell.episodes == 0) {
        cell.violation_rate = cell.phys_violation_rate = cell.collision_rate = cell.mean_collisions = cell.goal_rate =
            cell.max_sii = kNaN;
    } else {
        const double n = cell.episodes;
        cell.violation_rate = viol / n;
        cell.phys_violation_rate = phys / n;
        cell.collision_rate = coll / n;
        cell.mean_collisions = static_cast<double>(coll_sum) / n;
        cell.goal_rate = goal / n;
        cell.max_sii = sii / n;
    }
    cell.path_length_m = mean(path);
    cell.time_s = mean(time);
    return cell;
}

StudyComparison compare(const StudyCondition& c, const std::vector<const StudyRow*>& cond,
                        const std::vector<const StudyRow*>& blind, int resamples, std::uint64_t seed) {
    StudyComparison out;
    out.condition = c;
    std::vector<double> viol, path;
    for (std::size_t i = 0; i < cond.size(); ++i) {
        const StudyRow* a = cond[i];
        const StudyRow* b = blind[i];
        if (!a || !b) continue;
        ++out.pairs;
        viol.push_back(static_cast<double>(a->violation) - static_cast<double>(b->violation));
        if (a->violation && !b->violation) ++out.only_condition;
        if (!a->violation && b->violation) ++out.only_blind;
        if (a->reached_goal && b->reached_goal) path.push_back(a->path_length_m - b->path_length_m);
    }
    const metrics::ConfidenceInterval vi = metrics::bootstrap_mean_ci(viol, resamples, 0.95, seed);
    out.violation_diff = vi.estimate;
    out.violation_lo = vi.lo;
    out.violation_hi = vi.hi;
    out.violation_p = metrics::mcnemar_exact_p(out.only_condition, out.only_blind);
    out.path_pairs = static_cast<int>(path.size());
    const metrics::ConfidenceInterval pi = metrics::bootstrap_mean_ci(path, resamples, 0.95, seed + 1);
    out.path_diff_m = pi.estimate;
    out.path_lo = pi.lo;
    out.path_hi = pi.hi;
    out.path_p = path.empty() ? 1.0 : metrics::wilcoxon_signed_rank_p(path);
    return out;
}

// One group: `by_condition[c][k]` is the row of the group's k-th episode under condition c (or null).
StudyGroup make_group(proxemics::Emotion emotion, const std::vector<StudyCondition>& conditions,
                      const std::vector<std::vector<const StudyRow*>>& by_condition, int episodes, int resamples,
                      std::uint64_t seed) {
    StudyGroup g;
    g.emotion = emotion;
    g.episodes = episodes;
    std::size_t blind = conditions.size();
    for (std::size_t c = 0; c < conditions.size(); ++c) {
        g.cells.push_back(make_cell(conditions[c], by_condition[c]));
        if (conditions[c].kind == StudyConditionKind::blind) blind = c;
    }
    if (blind == conditions.size()) return g;
    for (std::size_t c = 0; c < conditions.size(); ++c) {
        if (c == blind) continue;
        const std::uint64_t s = seed * 1000003ull + static_cast<std::uint64_t>(emotion) * 101ull + c * 7ull;
        g.comparisons.push_back(compare(conditions[c], by_condition[c], by_condition[blind], resamples, s));
    }
    return g;
}

}  // namespace

const StudyCell* StudyGroup::cell(StudyConditionKind kind, double accuracy) const {
    for (const auto& c : cells)
        if (same_condition(c.condition, kind, accuracy)) return &c;
    return nullptr;
}

const StudyComparison* StudyGroup::comparison(StudyConditionKind kind, double accuracy) const {
    for (const auto& c : comparisons)
        if (same_condition(c.condition, kind, accuracy)) return &c;
    return nullptr;
}

StudySummary analyse_study(const std::vector<StudyRow>& rows, int resamples, std::uint64_t seed) {
    StudySummary s;
    // The conditions present.
    for (const auto& r : rows) {
        const StudyCondition c{r.condition, r.condition == StudyConditionKind::noisy ? r.accuracy : 1.0};
        bool known = false;
        for (const auto& k : s.conditions) known = known || same_condition(k, c.kind, c.accuracy);
        if (!known) s.conditions.push_back(c);
    }
    std::sort(s.conditions.begin(), s.conditions.end(), condition_before);
    auto condition_index = [&](const StudyRow& r) {
        for (std::size_t c = 0; c < s.conditions.size(); ++c)
            if (same_condition(s.conditions[c], r.condition, r.accuracy)) return c;
        return s.conditions.size();
    };
    // Episodes (sorted by index) and their rows per condition.
    std::map<int, std::vector<const StudyRow*>> episodes;
    for (const auto& r : rows) {
        auto& slots = episodes[r.episode];
        slots.resize(s.conditions.size(), nullptr);
        const std::size_t c = condition_index(r);
        require(slots[c] == nullptr, "analyse_study", "rows",
                "episode " + std::to_string(r.episode) + " " + s.conditions[c].label(), "appears twice");
        slots[c] = &r;
    }
    s.episodes = static_cast<int>(episodes.size());
    auto emotion_of = [](const std::vector<const StudyRow*>& slots) {
        for (const StudyRow* r : slots)
            if (r) return r->emotion;
        return proxemics::Emotion::unknown;
    };
    auto family_of = [](const std::vector<const StudyRow*>& slots) {
        for (const StudyRow* r : slots)
            if (r) return r->family;
        return StudyFamily::passing_standing;
    };
    // family = kStudyFamilyCount: any family.
    auto group = [&](proxemics::Emotion em, std::size_t family, StudyGroup& out) {
        std::vector<std::vector<const StudyRow*>> by_condition(s.conditions.size());
        int n = 0;
        for (const auto& [index, slots] : episodes) {
            if (em != proxemics::Emotion::unknown && emotion_of(slots) != em) continue;
            if (family < kStudyFamilyCount && family_of(slots) != static_cast<StudyFamily>(family)) continue;
            ++n;
            for (std::size_t c = 0; c < s.conditions.size(); ++c) by_condition[c].push_back(slots[c]);
        }
        if (n == 0) return false;
        const std::uint64_t group_seed = seed + 7919ull * family;
        out = make_group(em, s.conditions, by_condition, n, resamples, group_seed);
        out.has_family = family < kStudyFamilyCount;
        if (out.has_family) out.family = static_cast<StudyFamily>(family);
        return true;
    };
    const proxemics::Emotion emotions[] = {proxemics::Emotion::happy, proxemics::Emotion::neutral,
                                           proxemics::Emotion::angry};
    StudyGroup g;
    for (proxemics::Emotion em : emotions)
        if (group(em, kStudyFamilyCount, g)) s.emotions.push_back(g);
    group(proxemics::Emotion::unknown, kStudyFamilyCount, s.overall);
    for (std::size_t f = 0; f < kStudyFamilyCount; ++f)
        for (proxemics::Emotion em : emotions)
            if (group(em, f, g)) s.families.push_back(g);
    return s;
}

}  // namespace emonav::sim
