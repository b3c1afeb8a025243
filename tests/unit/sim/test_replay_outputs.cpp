// Replays of real episodes: the extraction from RunResult, its events against the episode's metrics,
// the files `emonav sim --out` and `emonav study --replays` write, and the walkers in paths.svg.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "emonav/report/palette.hpp"
#include "emonav/sim/replay.hpp"
#include "emonav_harness/outputs.hpp"
#include "emonav_harness/study_generator.hpp"
#include "emonav_harness/study_replays.hpp"
#include "html_checks.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using namespace emonav;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

sim::RunResult replay_scene(sim::PeopleSource source = sim::PeopleSource::ground_truth, bool diagnostics = false) {
    sim::RunnerParams rp;
    rp.people_source = source;
    rp.record_diagnostics = diagnostics;
    sim::Runner runner(rp);
    return runner.run(sim::load_scenario((test::source_dir() / "tests/data/replay_scene.yaml").string()));
}

bool same_poses(const std::vector<core::Pose2>& a, const std::vector<core::Pose2>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].position != b[i].position || a[i].yaw != b[i].yaw) return false;
    return true;
}

/// The recorded local trajectory of tick k.
std::vector<core::Pose2> recorded_trajectory(const sim::RunResult& r, std::size_t k) {
    const sim::NavTickLog& n = r.nav_log[k];
    return {r.trajectory_poses.begin() + static_cast<std::ptrdiff_t>(n.trajectory_begin),
            r.trajectory_poses.begin() + static_cast<std::ptrdiff_t>(n.trajectory_end)};
}

/// How many ticks of `d` have a global plan, a local trajectory, tracks, and a track with a predicted path.
struct DiagnosticCounts {
    std::size_t plans = 0, trajectories = 0, tracks = 0, predicted = 0;
};

DiagnosticCounts count_diagnostics(const report::ReplayData& d) {
    DiagnosticCounts c;
    for (const report::ReplayTick& tick : d.ticks) {
        c.plans += !tick.global_plan.empty();
        c.trajectories += !tick.local_trajectory.empty();
        c.tracks += !tick.tracks.empty();
        c.predicted += std::any_of(tick.tracks.begin(), tick.tracks.end(),
                                   [](const report::ReplayTrack& t) { return !t.predicted.empty(); });
    }
    return c;
}

struct EventCounts {
    int zone_entries = 0, contacts = 0, collisions = 0;
};

EventCounts count_events(const report::ReplayData& d) {
    EventCounts c;
    for (const report::ReplayEvent& e : report::replay_events(d)) {
        c.zone_entries += e.kind == report::ReplayEventKind::zone_entry;
        c.contacts += e.kind == report::ReplayEventKind::contact;
        c.collisions += e.kind == report::ReplayEventKind::collision;
    }
    return c;
}

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("emonav_test_" + name);
    fs::remove_all(dir);
    return dir;
}

}  // namespace

TEST_CASE("replay data: every tick of the run, events as the metrics count them") {
    const sim::RunResult r = replay_scene();
    const report::ReplayData d = sim::replay_data(r);
    REQUIRE(d.ticks.size() == r.ticks.size());
    REQUIRE(d.people.size() == 2);
    CHECK(d.name == "replay_scene");
    CHECK(d.robot_radius == r.robot_radius);
    CHECK(d.goal == r.goal);
    CHECK(d.outlines.size() == 4 + 1 + 3);  // walls, the box, the table and two chairs
    CHECK(d.people[0].emotion == proxemics::Emotion::angry);
    CHECK(d.people[1].age == proxemics::AgeGroup::child);
    CHECK(d.people[1].body_radius == Approx(0.18));
    CHECK(r.nav_log.empty());  // no diagnostics recorded: those parts stay empty
    const DiagnosticCounts none = count_diagnostics(d);
    CHECK(none.plans + none.trajectories + none.tracks == 0);
    for (std::size_t k = 0; k < r.ticks.size(); k += 17) {
        CHECK(d.ticks[k].robot.position == r.ticks[k].robot.position);
        CHECK(d.ticks[k].sii == r.sii[k].sii_true);
        for (std::size_t i = 0; i < 2; ++i) {
            CHECK(d.ticks[k].people[i].position == r.person_at(k, i).position);
            CHECK(d.ticks[k].people[i].planned_radius == r.planned_radius_at(k, i));
        }
    }
    const EventCounts c = count_events(d);
    CHECK(c.zone_entries == r.metrics.true_zone.entries);
    CHECK(c.zone_entries >= 1);  // the unknown angry person's true zone (the robot plans 1.0 m for 1.5 m)
    CHECK(c.contacts == r.metrics.collisions);
    CHECK(d.ticks.back().collisions == r.world_collisions);
    CHECK(sim::outcome_line(r).find("goal reached") != std::string::npos);

    sim::RunResult broken = r;
    broken.people_log.pop_back();
    CHECK_THROWS_WITH(sim::replay_data(broken), Catch::Contains("people_log.size()"));
    broken = r;
    broken.sii.pop_back();
    CHECK_THROWS_WITH(sim::replay_data(broken), Catch::Contains("sii.size()"));
}

TEST_CASE("replay data: the navigator's plan, local trajectory and predicted paths per tick") {
    for (const sim::PeopleSource source : {sim::PeopleSource::ground_truth, sim::PeopleSource::detector}) {
        INFO("people source " << sim::to_string(source));
        const sim::RunResult r = replay_scene(source, true);
        CHECK(r.state_hash == replay_scene(source, false).state_hash);  // recording does not change the run
        REQUIRE(r.nav_log.size() + 1 == r.ticks.size());
        CHECK(r.local_horizon_s == sim::RunnerParams{}.navigator.dwa.sim_time);
        const report::ReplayData d = sim::replay_data(r);
        const std::size_t n = d.ticks.size();
        const DiagnosticCounts c = count_diagnostics(d);
        INFO("plans " << c.plans << ", trajectories " << c.trajectories << ", tracks " << c.tracks << ", predicted "
                      << c.predicted << " of " << n << " ticks");
        CHECK(c.plans == n);                  // the goal is reachable throughout
        CHECK(c.trajectories >= n * 9 / 10);  // the DWA found a trajectory on almost every tick
        CHECK(c.tracks >= n / 2);             // the standing person is in view most of the way
        CHECK(c.predicted >= 30);             // the walker, while it walks in view (about 70 ticks)
        for (std::size_t k = 0; k + 1 < n; k += 13) {
            const sim::NavTickLog& log = r.nav_log[k];
            CHECK(same_poses(d.ticks[k].local_trajectory, recorded_trajectory(r, k)));
            const planning::Path& plan = r.plans[log.plan];
            REQUIRE(d.ticks[k].global_plan.size() == plan.size());
            for (std::size_t i = 0; i < plan.size(); ++i) CHECK(d.ticks[k].global_plan[i] == plan.poses[i].position);
            REQUIRE(d.ticks[k].tracks.size() == log.zones_end - log.zones_begin);
            for (std::size_t j = 0; j < d.ticks[k].tracks.size(); ++j) {
                const planning::MovingZone& z = r.zone_log[log.zones_begin + j];
                const report::ReplayTrack& tr = d.ticks[k].tracks[j];
                CHECK(tr.position == z.position);
                CHECK(tr.planned_radius == z.radius);
                if (z.velocity.isZero()) {
                    CHECK(tr.predicted.empty());  // a standing zone: no path
                    continue;
                }
                REQUIRE(tr.predicted.size() == 7);  // 0.25, 0.5, ..., 1.5 s and the 1.7 s horizon
                CHECK((tr.predicted.front() - z.centre_at(sim::kReplayPredictionStep)).norm() < 1e-12);
                CHECK((tr.predicted.back() - z.centre_at(r.local_horizon_s)).norm() < 1e-12);
            }
        }
        // The last tick (the navigator does not run at it) repeats the one before.
        CHECK(same_poses(d.ticks[n - 1].local_trajectory, d.ticks[n - 2].local_trajectory));
        CHECK(d.ticks[n - 1].global_plan == d.ticks[n - 2].global_plan);
        CHECK(report::replay_html(d).find("\"local_trajectories\":{\"paths\":[[") != std::string::npos);

        sim::RunResult broken = r;
        broken.nav_log.pop_back();
        CHECK_THROWS_WITH(sim::replay_data(broken), Catch::Contains("nav_log.size()"));
        broken = r;
        broken.nav_log[3].trajectory_end = r.trajectory_poses.size() + 1;
        CHECK_THROWS_WITH(sim::replay_data(broken), Catch::Contains("nav_log[3].trajectory_end"));
        broken = r;
        broken.nav_log[4].plan = r.plans.size();
        CHECK_THROWS_WITH(sim::replay_data(broken), Catch::Contains("nav_log[4].plan"));
        broken = r;
        broken.nav_log[5].zones_begin = broken.nav_log[5].zones_end + 1;
        CHECK_THROWS_WITH(sim::replay_data(broken), Catch::Contains("nav_log[5].zones_end"));
    }
}

TEST_CASE("plan vertices: the poses along a straight segment are left out, the polyline is the same") {
    // As the planner writes a path: every 0.1 m, each pose heading along its segment, the last the goal's yaw.
    const double up = 1.5707963267948966;
    planning::Path path;
    for (int i = 0; i < 10; ++i) path.poses.emplace_back(0.1 * i, 0.0, 0.0);  // along +x
    for (int i = 0; i < 5; ++i) path.poses.emplace_back(1.0, 0.1 * i, up);    // from the corner along +y
    path.poses.emplace_back(1.0, 0.5, 0.3);
    const planning::Path v = sim::plan_vertices(path);
    REQUIRE(v.size() == 3);
    CHECK(v.poses[0].position == path.poses[0].position);
    CHECK(v.poses[1].position == core::Vec2(1.0, 0.0));
    CHECK(v.poses[1].yaw == up);
    CHECK(v.poses[2].position == core::Vec2(1.0, 0.5));
    CHECK(v.poses[2].yaw == 0.3);
    CHECK(sim::plan_vertices(planning::Path{}).empty());
    planning::Path two;
    two.poses = {core::Pose2(0, 0, 0), core::Pose2(1, 0, 0)};
    CHECK(sim::plan_vertices(two).size() == 2);
}

TEST_CASE("episode outputs: replay.html beside the figures, index.html linking every episode") {
    const sim::RunResult r = replay_scene();
    const fs::path dir = fresh_dir("replay_outputs");
    sim::write_episode_outputs(r, (dir / r.name).string());
    sim::RunResult other = r;
    other.name = "second";
    sim::write_episode_outputs(other, (dir / other.name).string());
    sim::write_episode_index({r, other}, dir.string(), "two runs");
    const std::string html = slurp(dir / r.name / "replay.html");
    CHECK(html.find("\"name\":\"replay_scene\"") != std::string::npos);
    CHECK(test::external_references(html).empty());
    const std::string index = slurp(dir / "index.html");
    CHECK(index.find("<a href=\"replay_scene/replay.html\">replay</a>") != std::string::npos);
    CHECK(index.find("<a href=\"second/replay.html\">replay</a>") != std::string::npos);
    CHECK(index.find("<td>replay_scene</td><td>yes</td>") != std::string::npos);
    const std::vector<std::string> cells = sim::summary_cells(r);
    CHECK(cells.size() == sim::summary_header().size());
    CHECK(sim::summary_markdown({r}).find("| " + cells[6] + " |") != std::string::npos);  // same cells as summary.md
    fs::remove_all(dir);
}

TEST_CASE("paths figure: a walker's zone at the closest approach, with the robot then") {
    const sim::RunResult r = replay_scene();
    const report::PathsFigureInput fig = sim::paths_figure(r);
    REQUIRE(fig.people.size() == 2);
    // The walker (person 2): its zone where it was when the robot came closest, not at its start.
    std::size_t closest = 0;
    double best = 1e9;
    for (std::size_t k = 0; k < r.ticks.size(); ++k) {
        const double d = (r.person_at(k, 1).position - r.ticks[k].robot.position).norm();
        if (d < best) {
            best = d;
            closest = k;
        }
    }
    const report::FigurePerson& walker = fig.people[1];
    CHECK(walker.position == r.person_at(closest, 1).position);
    CHECK((walker.position - r.person_at(0, 1).position).norm() > 1.0);
    CHECK(walker.has_encounter);
    CHECK(walker.encounter_robot == r.ticks[closest].robot.position);
    CHECK(walker.encounter_t == r.ticks[closest].t);
    CHECK(walker.colour == report::palette::emotion(proxemics::Emotion::happy));
    CHECK((fig.people[0].position - r.person_at(0, 0).position).norm() < 0.01);  // standing
    CHECK(fig.paths.size() == 2);                                                // the robot and the walker
}

TEST_CASE("study replays: collisions first, then the highest SII; re-runs give the study's rows") {
    std::vector<sim::StudyRow> rows(5);
    const double sii[] = {0.3, 0.9, 0.1, 0.5, 0.9};
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i].max_sii = sii[i];
    rows[2].person_collisions = 1;
    rows[3].collisions = 2;
    CHECK(sim::select_replay_sample(rows, 10) == std::vector<std::size_t>{3, 2, 1, 4, 0});
    CHECK(sim::select_replay_sample(rows, 3) == std::vector<std::size_t>{3, 2, 1});
    CHECK(sim::select_replay_sample(rows, 0).empty());
    CHECK_THROWS_WITH(sim::select_replay_sample(rows, -1), Catch::Contains("count"));

    sim::StudyConfig config;
    config.episodes = 4;
    config.seed = 3;
    config.accuracies = {1.0, 0.85};
    const std::vector<sim::StudyRow> study = sim::run_study(config);
    for (const std::size_t i : {std::size_t{1}, std::size_t{8}}) {  // blind of episode 0, noisy of episode 2
        const sim::RunResult again = sim::rerun_study_row(config, study[i]);
        CHECK(again.name == sim::replay_name(study[i]));
        CHECK(again.metrics.max_sii_true == study[i].max_sii);
        CHECK(again.metrics.path_length_m == study[i].path_length_m);
        CHECK(again.world_collisions == study[i].collisions);
    }
    CHECK(sim::replay_name(study[5]) == "study_1_noisy_0.85");
    sim::StudyRow foreign = study[0];
    foreign.condition = sim::StudyConditionKind::noisy;
    foreign.accuracy = 0.5;
    CHECK_THROWS_WITH(sim::rerun_study_row(config, foreign), Catch::Contains("noisy_0.5"));
    foreign = study[0];
    foreign.episode = 4;
    CHECK_THROWS_WITH(sim::rerun_study_row(config, foreign), Catch::Contains("row.episode"));

    const fs::path dir = fresh_dir("study_replays");
    const std::vector<std::string> names = sim::write_study_replays(config, study, 2, dir.string());
    REQUIRE(names.size() == 2);
    CHECK(names[0] == sim::replay_name(study[sim::select_replay_sample(study, 1)[0]]));
    const std::string index = slurp(dir / "index.html");
    for (const std::string& n : names) {
        CHECK(fs::exists(dir / n / "replay.html"));
        CHECK(index.find("href=\"" + n + "/replay.html\"") != std::string::npos);
    }
    fs::remove_all(dir);
}
