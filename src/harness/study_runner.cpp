// The study's parallel executor: (episode, condition) work items over a pool of threads, one Runner per
// thread and condition, results written by index.
#include "emonav_harness/study_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "emonav/core/error.hpp"
#include "emonav/perception/default_model.hpp"
#include "emonav_harness/study_generator.hpp"

namespace emonav::sim {

std::string StudyShard::label() const { return std::to_string(index) + "/" + std::to_string(count); }

void StudyShard::validate() const {
    if (count < 1 || index < 0 || index >= count)
        throw field_error("StudyShard", "--shard", label(), "expected K/N with 0 <= K < N");
}

StudyShard parse_study_shard(std::string_view text, std::string_view where) {
    const std::string shown(text);
    auto number = [&](std::string_view part, int& out) {
        if (part.empty() || part.size() > 6) return false;
        int v = 0;
        for (char c : part) {
            if (c < '0' || c > '9') return false;
            v = v * 10 + (c - '0');
        }
        out = v;
        return true;
    };
    const std::size_t slash = text.find('/');
    StudyShard shard;
    if (slash == std::string_view::npos || !number(text.substr(0, slash), shard.index) ||
        !number(text.substr(slash + 1), shard.count) || shard.count < 1 || shard.count > 100000 ||
        shard.index >= shard.count)
        throw field_error(std::string(where), "shard", shown, "expected K/N with 0 <= K < N <= 100000, e.g. 0/4");
    return shard;
}

RunnerParams study_runner_params(const StudyConfig& config, const StudyCondition& condition) {
    RunnerParams rp;
    rp.people_source = config.people_source;
    rp.navigator.local_controller = config.local_planner;
    rp.leg_model = config.leg_model;
    rp.emotion_accuracy = condition.kind == StudyConditionKind::noisy ? condition.accuracy : 1.0;
    return rp;
}

namespace {

StudyRow make_row(const StudyEpisode& e, const StudyCondition& c, const RunResult& r) {
    StudyRow row;
    row.episode = e.index;
    row.family = e.family;
    row.seed = e.seed;
    row.emotion = e.emotion;
    row.age = e.age;
    row.people = e.people;
    row.walker_speed = e.walker_speed;
    row.laser_noise = e.laser_noise;
    row.condition = c.kind;
    row.accuracy = c.accuracy;
    const metrics::EpisodeMetrics& m = r.metrics;
    row.reached_goal = r.reached_goal;
    row.collisions = r.world_collisions;
    row.person_collisions = m.collisions;
    row.max_sii = m.max_sii_true;
    row.violation = m.psych_violation;
    row.phys_violation = m.phys_violation;
    row.path_length_m = m.path_length_m;
    row.straight_m = (e.scenario.goal.position - e.scenario.robot_start.position).norm();
    row.time_s = m.duration_s;
    row.min_center_distance_m = m.min_center_distance_m;
    row.min_surface_distance_m = m.min_surface_distance_m;
    row.time_above_threshold_s = m.time_above_comfort_true_s;
    row.true_zone_entries = m.true_zone.entries;
    row.plan_failures = r.plan_failures;
    row.wall_time_s = r.wall_time_s;
    return row;
}

// The Runners of one worker thread, one per condition (their params differ in the emotion accuracy).
class WorkerRunners {
public:
    WorkerRunners(const StudyConfig& config, const std::vector<StudyCondition>& conditions,
                  const perception::RandomForest* forest) {
        for (const auto& c : conditions) {
            const RunnerParams rp = study_runner_params(config, c);
            if (rp.people_source == PeopleSource::detector && forest) runners_.emplace_back(rp, *forest);
            else runners_.emplace_back(rp);
        }
    }
    Runner& operator[](std::size_t condition) { return runners_[condition]; }

private:
    std::vector<Runner> runners_;
};

}  // namespace

std::vector<StudyRow> run_study(const StudyConfig& config, const StudyRunOptions& options,
                                const perception::RandomForest* forest) {
    config.validate();
    options.shard.validate();
    const std::vector<StudyCondition> conditions = config.conditions();
    const std::size_t nc = conditions.size();
    // The shard's episodes, in increasing order (all of them for the default shard 0/1).
    std::vector<int> episodes;
    for (int e = 0; e < config.episodes; ++e)
        if (options.shard.contains(e)) episodes.push_back(e);
    const std::size_t total = episodes.size() * nc;
    // Validate the loop's params once, in this thread, so that misuse surfaces before any work starts.
    for (const auto& c : conditions) {
        study_runner_params(config, c).validate();
    }
    // The detector's forest is loaded once and copied into each worker's Runners.
    std::optional<perception::RandomForest> loaded;
    if (config.people_source == PeopleSource::detector && !forest) {
        loaded = perception::RandomForest::load(config.leg_model.empty() ? perception::default_leg_model_path()
                                                                         : config.leg_model);
        forest = &*loaded;
    }
    unsigned jobs = options.jobs > 0 ? static_cast<unsigned>(options.jobs) : std::thread::hardware_concurrency();
    jobs = std::max(1u, std::min<unsigned>(jobs, static_cast<unsigned>(std::max<std::size_t>(1, total))));

    std::vector<StudyRow> rows(total);
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex mutex;  // guards error, done and the progress callback
    std::exception_ptr error;
    std::size_t done = 0;

    auto worker = [&]() {
        try {
            std::optional<WorkerRunners> runners;
            runners.emplace(config, conditions, forest);
            // Work items are (episode, condition) in episode-major order; a worker that draws several
            // conditions of the same episode in a row reuses the generated episode.
            std::optional<StudyEpisode> episode;
            while (!stop.load()) {
                const std::size_t item = next.fetch_add(1);
                if (item >= total) break;
                const int e = episodes[item / nc];
                const std::size_t c = item % nc;
                if (!episode || episode->index != e) episode = generate_study_episode(config, e);
                const Scenario sc = apply_study_condition(*episode, conditions[c]);
                const RunResult r = (*runners)[c].run(sc);
                rows[item] = make_row(*episode, conditions[c], r);
                std::lock_guard<std::mutex> lock(mutex);
                ++done;
                if (options.progress) options.progress(done, total);
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(mutex);
            if (!error) error = std::current_exception();
            stop.store(true);
        }
    };

    if (jobs == 1) {
        worker();
    } else {
        std::vector<std::thread> threads;
        threads.reserve(jobs);
        for (unsigned j = 0; j < jobs; ++j) threads.emplace_back(worker);
        for (auto& t : threads) t.join();
    }
    if (error) std::rethrow_exception(error);
    return rows;
}

}  // namespace emonav::sim
