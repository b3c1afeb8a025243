// emonav soak: random scenarios through the closed loop; prints the counts and the memory trend.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "emonav/perception/default_model.hpp"
#include "emonav/report/output_folder.hpp"
#include "emonav/sim.hpp"
#include "emonav_harness/soak.hpp"
#include "exit_codes.hpp"
#include "progress.hpp"

namespace emonav::cli {

namespace {

struct SoakOptions {
    int scenarios = 200;
    std::uint64_t seed = 1;
    int jobs = 1;
    std::string people_source = "detector";
    std::string leg_model;  // empty: perception::default_leg_model_path(), as emonav sim
    std::string local_planner = "dwa";
    double duration = 45.0;
    int max_people = 20;
    bool verbose = false;
    std::string out_dir;  // empty: no files, the report on stdout only
    bool json = false;
};

double mib(std::size_t bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); }

/// The report printed at the end (and written to summary.txt with --out).
std::string report_text(const SoakOptions& o, const sim::SoakParams& sp, const sim::SoakReport& r, std::size_t rss0) {
    const auto& first = r.episodes.front();
    const auto& last = r.episodes.back();
    std::size_t peak = 0;
    for (const auto& e : r.episodes) peak = std::max(peak, e.rss_bytes);
    char line[512];
    std::string out;
    std::snprintf(line, sizeof line, "soak: people_source=%s local_planner=%s seed=%llu jobs=%d\n",
                  o.people_source.c_str(), o.local_planner.c_str(), static_cast<unsigned long long>(sp.seed), sp.jobs);
    out += line;
    std::snprintf(line, sizeof line,
                  "episodes %zu  goals %d  time_limit %d  episodes_with_collision %d  world_collisions %d  "
                  "people_collisions %d  psych_violations %d\n",
                  r.episodes.size(), r.reached_goal, r.time_limit, r.episodes_with_collision, r.world_collisions,
                  r.people_collisions, r.psych_violations);
    out += line;
    std::snprintf(line, sizeof line, "contacts: robot_caused %d  other %d\n", r.robot_caused_contacts,
                  r.other_contacts);
    out += line;
    std::snprintf(line, sizeof line, "time limits: stuck %d  blocked %d  infeasible %d  slow %d\n",
                  r.ends[static_cast<std::size_t>(sim::EpisodeEnd::stuck)],
                  r.ends[static_cast<std::size_t>(sim::EpisodeEnd::blocked)],
                  r.ends[static_cast<std::size_t>(sim::EpisodeEnd::infeasible)],
                  r.ends[static_cast<std::size_t>(sim::EpisodeEnd::slow)]);
    out += line;
    std::snprintf(line, sizeof line, "feasible without people %d, of which reached the goal %d\n", r.feasible,
                  r.feasible_reached_goal);
    out += line;
    const char* names[] = {"happy", "neutral", "angry"};
    for (std::size_t i = 0; i < 3; ++i) {
        std::snprintf(line, sizeof line, "zone violations %-7s %d of %d people\n", names[i],
                      r.zone_violations_by_emotion[i], r.people_by_emotion[i]);
        out += line;
    }
    std::snprintf(line, sizeof line, "rss MiB: start %.1f  after first episode %.1f  after last %.1f  peak %.1f\n",
                  mib(rss0), mib(first.rss_bytes), mib(last.rss_bytes), mib(peak));
    out += line;
    std::snprintf(line, sizeof line, "wall %.1f s  slowest episode %.2f s\n", r.wall_time_s, r.max_episode_wall_s);
    out += line;
    return out;
}

/// The totals as one JSON object (`emonav soak --json`).
nlohmann::json report_json(const sim::SoakReport& r) {
    nlohmann::json j;
    j["episodes"] = r.episodes.size();
    j["reached_goal"] = r.reached_goal;
    j["robot_caused_contacts"] = r.robot_caused_contacts;
    j["other_contacts"] = r.other_contacts;
    j["people_collisions"] = r.people_collisions;
    nlohmann::json limits;
    for (sim::EpisodeEnd e :
         {sim::EpisodeEnd::stuck, sim::EpisodeEnd::blocked, sim::EpisodeEnd::infeasible, sim::EpisodeEnd::slow})
        limits[std::string(sim::to_string(e))] = r.ends[static_cast<std::size_t>(e)];
    j["time_limits"] = limits;
    j["feasible_without_people"] = r.feasible;
    j["feasible_reached_goal"] = r.feasible_reached_goal;
    j["psych_violations"] = r.psych_violations;
    j["wall_time_s"] = r.wall_time_s;
    return j;
}

/// One row per episode, in episode order.
void write_episodes_csv(const std::string& path, const sim::SoakReport& r) {
    std::ofstream f(path);
    f << "episode,seed,people,reached_goal,end,feasible_without_people,sim_time_s,wall_time_s,world_collisions,"
         "robot_caused_contacts,other_contacts,people_collisions,psych_violation,rss_mib\n";
    for (std::size_t k = 0; k < r.episodes.size(); ++k) {
        const sim::SoakEpisode& e = r.episodes[k];
        f << k << "," << e.seed << "," << e.people << "," << (e.reached_goal ? 1 : 0) << "," << sim::to_string(e.end)
          << "," << (e.feasible_without_people ? 1 : 0) << "," << e.sim_time_s << "," << e.wall_time_s << ","
          << e.world_collisions << "," << e.robot_caused_contacts << "," << e.other_contacts << ","
          << e.people_collisions << "," << (e.psych_violation ? 1 : 0) << "," << mib(e.rss_bytes) << "\n";
    }
    f.flush();
    if (!f) throw Error(path + ": cannot write");
}

int run_soak(const SoakOptions& o) {
    sim::SoakParams sp;
    sp.scenarios = o.scenarios;
    sp.seed = o.seed;
    sp.jobs = o.jobs;
    sp.generator.duration = o.duration;
    sp.generator.max_people = o.max_people;
    sp.generator.min_people = std::min(sp.generator.min_people, o.max_people);
    sp.validate();
    // Every loop choice is explicit here, so the soak does not follow changes of the runner defaults.
    sim::RunnerParams rp;
    rp.people_source = sim::parse_people_source(o.people_source, "--people-source");
    rp.navigator.local_controller = sim::parse_local_planner(o.local_planner, "--local-planner");
    rp.leg_model = o.leg_model;
    if (!o.out_dir.empty()) report::OutputFolder::check(o.out_dir, "emonav soak");  // before loading the model
    perception::RandomForest forest;
    if (rp.people_source == sim::PeopleSource::detector) {
        if (rp.leg_model.empty()) rp.leg_model = perception::default_leg_model_path();
        forest = perception::RandomForest::load(rp.leg_model);
    }
    std::optional<report::OutputFolder> out;
    if (!o.out_dir.empty()) out.emplace(o.out_dir, "emonav soak");

    const std::size_t rss0 = sim::resident_set_bytes();
    Progress progress(std::cerr, Progress::stderr_is_terminal(), "soak", static_cast<double>(sp.scenarios));
    int done = 0;
    const sim::SoakReport r = sim::run_soak(sp, rp, forest, [&](const sim::SoakEpisode& e) {
        ++done;  // serialised by run_soak
        if (o.verbose) {
            char line[320];
            std::snprintf(line, sizeof line,
                          "seed %llu people %d goal %d end %s sim %.1f s wall %.2f s contacts %d (robot %d, other %d) "
                          "people_collisions %d shrinks %ld rss %.1f MiB",
                          static_cast<unsigned long long>(e.seed), e.people, e.reached_goal ? 1 : 0,
                          std::string(sim::to_string(e.end)).c_str(), e.sim_time_s, e.wall_time_s, e.world_collisions,
                          e.robot_caused_contacts, e.other_contacts, e.people_collisions, e.zone_shrink_steps,
                          mib(e.rss_bytes));
            progress.item(done, line);
        } else {
            progress.update(done);
        }
    });
    const std::string text = report_text(o, sp, r, rss0);
    std::string where = "stdout only (--out DIR keeps it in files)";
    if (out) {
        std::ofstream f(out->file("summary.txt"));
        f << "leg model: " << (rp.people_source == sim::PeopleSource::detector ? rp.leg_model : "(none)") << "\n"
          << text;
        f.flush();
        if (!f) throw Error(out->file("summary.txt") + ": cannot write");
        write_episodes_csv(out->file("episodes.csv"), r);
        out->seal();
        where = o.out_dir + " (summary.txt, episodes.csv)";
    }
    if (o.json) {
        std::printf("%s\n", report_json(r).dump(2).c_str());
    } else {
        std::fputs(text.c_str(), stdout);
    }
    std::fflush(stdout);
    progress.finish("soak: " + std::to_string(r.episodes.size()) + " episodes in " + clock_text(progress.elapsed()) +
                    "; outputs in " + where);
    return kExitOk;
}

}  // namespace

void add_soak_command(CLI::App& app, int& exit_code) {
    auto opts = std::make_shared<SoakOptions>();
    CLI::App* cmd = app.add_subcommand(
        "soak",
        "Run seeded random scenarios (rooms, furniture, 1-20 people) through the closed loop and count outcomes");
    cmd->add_option("--scenarios", opts->scenarios, "Number of episodes (default 200)");
    cmd->add_option("--seed", opts->seed,
                    "Soak seed (default 1); episode k uses a hash of (seed, k), so different seeds share no episodes");
    cmd->add_option("--jobs", opts->jobs, "Worker threads, one Runner each (default 1)");
    cmd->add_option("--people-source", opts->people_source, "detector (default) or ground_truth");
    cmd->add_option(
        "--leg-model", opts->leg_model,
        "Forest file for the detector (default: the shipped models/legs_default.forest, or $EMONAV_LEG_MODEL)");
    cmd->add_option("--local-planner", opts->local_planner, "dwa (default) or follower");
    cmd->add_option("--duration", opts->duration, "Episode time limit [s] (default 45)");
    cmd->add_option("--max-people", opts->max_people, "Most people per scenario (default 20)");
    cmd->add_flag("--verbose", opts->verbose, "One line per episode");
    cmd->add_option("--out", opts->out_dir,
                    "Also write summary.txt and episodes.csv into this folder (an earlier emonav run's folder is "
                    "replaced whole, any other non-empty folder is refused)");
    cmd->add_flag("--json", opts->json, "Print the totals as one JSON object instead of the text report");
    cmd->callback([opts, &exit_code]() { exit_code = run_soak(*opts); });
}

}  // namespace emonav::cli
