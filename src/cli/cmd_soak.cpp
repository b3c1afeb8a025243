// emonav soak: random scenarios through the closed loop; prints the counts and the memory trend.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "emonav/sim.hpp"

namespace emonav::cli {

namespace {

struct SoakOptions {
    int scenarios = 200;
    std::uint64_t seed = 1;
    int jobs = 1;
    std::string people_source = "detector";
    std::string leg_model = "models/legs_default.forest";
    std::string local_planner = "dwa";
    double duration = 45.0;
    int max_people = 20;
    bool verbose = false;
    bool json = false;
};

double mib(std::size_t bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); }

}  // namespace

void add_soak_command(CLI::App& app, int& exit_code) {
    auto opts = std::make_shared<SoakOptions>();
    CLI::App* cmd = app.add_subcommand(
        "soak", "Run seeded random scenarios (rooms, furniture, 1-20 people) through the closed loop and count outcomes");
    cmd->add_option("--scenarios", opts->scenarios, "Number of episodes (default 200)");
    cmd->add_option("--seed", opts->seed, "Scenario k uses seed + k (default 1)");
    cmd->add_option("--jobs", opts->jobs, "Worker threads, one Runner each (default 1)");
    cmd->add_option("--people-source", opts->people_source, "detector (default) or ground_truth");
    cmd->add_option("--leg-model", opts->leg_model, "Forest file for the detector (default models/legs_default.forest)");
    cmd->add_option("--local-planner", opts->local_planner, "dwa (default) or follower");
    cmd->add_option("--duration", opts->duration, "Episode time limit [s] (default 45)");
    cmd->add_option("--max-people", opts->max_people, "Most people per scenario (default 20)");
    cmd->add_flag("--verbose", opts->verbose, "One line per episode");
    cmd->add_flag("--json", opts->json, "Print the totals as one JSON object instead of the text report");
    cmd->callback([opts, &exit_code]() {
        sim::SoakParams sp;
        sp.scenarios = opts->scenarios;
        sp.seed = opts->seed;
        sp.jobs = opts->jobs;
        sp.generator.duration = opts->duration;
        sp.generator.max_people = opts->max_people;
        sp.generator.min_people = std::min(sp.generator.min_people, opts->max_people);
        // Every loop choice is explicit here, so the soak does not follow changes of the runner defaults.
        sim::RunnerParams rp;
        rp.people_source = sim::parse_people_source(opts->people_source, "--people-source");
        rp.navigator.local_controller = sim::parse_local_planner(opts->local_planner, "--local-planner");
        rp.leg_model = opts->leg_model;
        perception::RandomForest forest;
        if (rp.people_source == sim::PeopleSource::detector) forest = perception::RandomForest::load(opts->leg_model);
        const std::size_t rss0 = sim::resident_set_bytes();
        const bool verbose = opts->verbose;
        const sim::SoakReport r = sim::run_soak(sp, rp, forest, [verbose](const sim::SoakEpisode& e) {
            if (!verbose) return;
            std::fprintf(stderr,
                         "seed %llu people %d goal %d end %s sim %.1f s wall %.2f s contacts %d (robot %d, other %d) "
                         "people_collisions %d shrinks %ld rss %.1f MiB\n",
                         static_cast<unsigned long long>(e.seed), e.people, e.reached_goal ? 1 : 0,
                         std::string(sim::to_string(e.end)).c_str(), e.sim_time_s, e.wall_time_s, e.world_collisions,
                         e.robot_caused_contacts, e.other_contacts, e.people_collisions, e.zone_shrink_steps,
                         mib(e.rss_bytes));
        });
        if (opts->json) {
            nlohmann::json j;
            j["episodes"] = r.episodes.size();
            j["reached_goal"] = r.reached_goal;
            j["robot_caused_contacts"] = r.robot_caused_contacts;
            j["other_contacts"] = r.other_contacts;
            j["people_collisions"] = r.people_collisions;
            nlohmann::json limits;
            for (sim::EpisodeEnd e : {sim::EpisodeEnd::stuck, sim::EpisodeEnd::blocked, sim::EpisodeEnd::infeasible,
                                      sim::EpisodeEnd::slow})
                limits[std::string(sim::to_string(e))] = r.ends[static_cast<std::size_t>(e)];
            j["time_limits"] = limits;
            j["feasible_without_people"] = r.feasible;
            j["feasible_reached_goal"] = r.feasible_reached_goal;
            j["psych_violations"] = r.psych_violations;
            j["wall_time_s"] = r.wall_time_s;
            std::printf("%s\n", j.dump(2).c_str());
            exit_code = 0;
            return;
        }
        const auto& first = r.episodes.front();
        const auto& last = r.episodes.back();
        std::size_t peak = 0;
        for (const auto& e : r.episodes) peak = std::max(peak, e.rss_bytes);
        std::printf("soak: people_source=%s local_planner=%s seed=%llu jobs=%d\n", opts->people_source.c_str(),
                    opts->local_planner.c_str(), static_cast<unsigned long long>(sp.seed), sp.jobs);
        std::printf("episodes %zu  goals %d  time_limit %d  episodes_with_collision %d  world_collisions %d  "
                    "people_collisions %d  psych_violations %d\n",
                    r.episodes.size(), r.reached_goal, r.time_limit, r.episodes_with_collision, r.world_collisions,
                    r.people_collisions, r.psych_violations);
        std::printf("contacts: robot_caused %d  other %d\n", r.robot_caused_contacts, r.other_contacts);
        std::printf("time limits: stuck %d  blocked %d  infeasible %d  slow %d\n",
                    r.ends[static_cast<std::size_t>(sim::EpisodeEnd::stuck)],
                    r.ends[static_cast<std::size_t>(sim::EpisodeEnd::blocked)],
                    r.ends[static_cast<std::size_t>(sim::EpisodeEnd::infeasible)],
                    r.ends[static_cast<std::size_t>(sim::EpisodeEnd::slow)]);
        std::printf("feasible without people %d, of which reached the goal %d\n", r.feasible, r.feasible_reached_goal);
        const char* names[] = {"happy", "neutral", "angry"};
        for (std::size_t i = 0; i < 3; ++i)
            std::printf("zone violations %-7s %d of %d people\n", names[i], r.zone_violations_by_emotion[i],
                        r.people_by_emotion[i]);
        std::printf("rss MiB: start %.1f  after first episode %.1f  after last %.1f  peak %.1f\n", mib(rss0),
                    mib(first.rss_bytes), mib(last.rss_bytes), mib(peak));
        std::printf("wall %.1f s  slowest episode %.2f s\n", r.wall_time_s, r.max_episode_wall_s);
        exit_code = 0;
    });
}

}  // namespace emonav::cli
