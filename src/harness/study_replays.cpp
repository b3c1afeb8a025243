// A study's replay sample: the episodes with collisions and the highest SII, re-run and written out.
#include "emonav_harness/study_replays.hpp"

#include <algorithm>
#include <numeric>
#include <optional>

#include "emonav/perception/default_model.hpp"
#include "emonav_harness/outputs.hpp"
#include "emonav_harness/study_generator.hpp"

namespace emonav::sim {

namespace {

bool collided(const StudyRow& r) { return r.collisions > 0 || r.person_collisions > 0; }

std::size_t condition_index(const StudyConfig& config, const StudyRow& row) {
    const std::vector<StudyCondition> conditions = config.conditions();
    for (std::size_t c = 0; c < conditions.size(); ++c)
        if (conditions[c].kind == row.condition &&
            (row.condition != StudyConditionKind::noisy || conditions[c].accuracy == row.accuracy))
            return c;
    StudyCondition wanted{row.condition, row.accuracy};
    throw field_error("rerun_study_row", "row.condition", wanted.label(), "is not a condition of this study");
}

}  // namespace

std::vector<std::size_t> select_replay_sample(const std::vector<StudyRow>& rows, int count) {
    require(count >= 0, "select_replay_sample", "count", count, "must be >= 0");
    std::vector<std::size_t> order(rows.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (collided(rows[a]) != collided(rows[b])) return collided(rows[a]);
        return rows[a].max_sii > rows[b].max_sii;
    });
    order.resize(std::min(order.size(), static_cast<std::size_t>(count)));
    return order;
}

std::string replay_name(const StudyRow& row) {
    return "study_" + std::to_string(row.episode) + "_" + StudyCondition{row.condition, row.accuracy}.label();
}

RunResult rerun_study_row(const StudyConfig& config, const StudyRow& row, const perception::RandomForest* forest) {
    config.validate();
    require(row.episode >= 0 && row.episode < config.episodes, "rerun_study_row", "row.episode", row.episode,
            "must lie in [0, episodes = " + std::to_string(config.episodes) + ")");
    const StudyCondition condition = config.conditions()[condition_index(config, row)];
    const StudyEpisode episode = generate_study_episode(config, row.episode);
    Scenario scenario = apply_study_condition(episode, condition);
    RunnerParams params = study_runner_params(config, condition);
    params.record_diagnostics = true;  // for the replay page; the run itself is the same
    std::optional<Runner> runner;
    if (params.people_source == PeopleSource::detector && forest) runner.emplace(params, *forest);
    else runner.emplace(params);
    RunResult result = runner->run(scenario);
    result.name = replay_name(row);
    return result;
}

std::vector<std::string> write_study_replays(const StudyConfig& config, const std::vector<StudyRow>& rows, int count,
                                             const std::string& dir, const perception::RandomForest* forest) {
    std::optional<perception::RandomForest> loaded;
    if (config.people_source == PeopleSource::detector && !forest) {
        loaded = perception::RandomForest::load(config.leg_model.empty() ? perception::default_leg_model_path()
                                                                         : config.leg_model);
        forest = &*loaded;
    }
    std::vector<RunResult> results;
    std::vector<std::string> names;
    for (const std::size_t i : select_replay_sample(rows, count)) {
        results.push_back(rerun_study_row(config, rows[i], forest));
        write_episode_outputs(results.back(), dir + "/" + results.back().name);
        names.push_back(results.back().name);
    }
    write_episode_index(results, dir, "emonav study: replays",
                        std::to_string(results.size()) + " of " + std::to_string(rows.size()) +
                            " episode-conditions: every one with a collision first, then the highest max SII "
                            "(true zones)");
    return names;
}

}  // namespace emonav::sim
