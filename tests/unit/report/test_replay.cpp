// The replay's data checks, its events against analytic crossing times, and the page: one file, its data
// as written, nothing outside itself.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "emonav/report/episode_index.hpp"
#include "emonav/report/replay.hpp"
#include "html_checks.hpp"

namespace r = emonav::report;
using emonav::core::Pose2;
using emonav::core::Vec2;

namespace {

/// The robot drives along y = 0 from x = 0 at 1 m/s for `ticks` ticks of 0.1 s; one angry person stands at
/// (5, 0.5): true zone 1.5 m, body 0.25 m; robot radius 0.3 m.
r::ReplayData straight_pass(int ticks = 101) {
    r::ReplayData d;
    d.name = "pass";
    d.bounds_min = Vec2(-1, -2);
    d.bounds_max = Vec2(11, 2);
    d.outlines.push_back({Vec2(2, 1.5), Vec2(3, 1.5), Vec2(3, 1.8), Vec2(2, 1.8)});
    d.has_goal = true;
    d.goal = Vec2(10, 0);
    d.people.push_back({7, emonav::proxemics::Emotion::angry, emonav::proxemics::AgeGroup::adult, 1.5, 0.25});
    for (int k = 0; k < ticks; ++k) {
        r::ReplayTick t;
        t.t = 0.1 * k;
        t.robot = Pose2(0.1 * k, 0.0, 0.0);
        t.people.push_back({Vec2(5.0, 0.5), Vec2::Zero(), 1.0});
        d.ticks.push_back(t);
    }
    return d;
}

/// The JSON a page embeds.
nlohmann::json embedded_data(const std::string& html) {
    const std::string open = "<script type=\"application/json\" id=\"replay-data\">";
    const std::size_t begin = html.find(open);
    REQUIRE(begin != std::string::npos);
    const std::size_t end = html.find("</script>", begin);
    REQUIRE(end != std::string::npos);
    return nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

}  // namespace

TEST_CASE("replay events: zone entries and contacts at the analytic crossing ticks") {
    r::ReplayData d = straight_pass();
    // Zone: (x - 5)^2 + 0.25 < 1.5^2  <=>  |x - 5| < sqrt(2) = 1.414: first inside at x = 3.6 (tick 36),
    // outside again from x = 6.5 (tick 65). Contact: distance - 0.3 - 0.25 < 0  <=>  |x - 5| < 0.229
    // (sqrt(0.55^2 - 0.25)): first at x = 4.8 (tick 48).
    const auto events = r::replay_events(d);
    REQUIRE(events.size() == 2);
    CHECK(events[0].kind == r::ReplayEventKind::zone_entry);
    CHECK(events[0].tick == 36);
    CHECK(events[0].person == 0);
    CHECK(events[1].kind == r::ReplayEventKind::contact);
    CHECK(events[1].tick == 48);
    CHECK(r::to_string(events[1].kind) == "contact");

    // Driving back in: a second entry. A collision count that rises at ticks 10 and 12 gives two events.
    for (int k = 0; k < 19; ++k) {  // back to x = 5.25: into the zone again, not into contact
        r::ReplayTick t = d.ticks.back();
        t.t += 0.1;
        t.robot.position.x() -= 0.25;
        d.ticks.push_back(t);
    }
    d.ticks[10].collisions = 1;
    d.ticks[11].collisions = 1;
    for (std::size_t k = 12; k < d.ticks.size(); ++k) d.ticks[k].collisions = 2;
    const auto again = r::replay_events(d);
    int entries = 0, contacts = 0, collisions = 0;
    for (const auto& e : again) {
        entries += e.kind == r::ReplayEventKind::zone_entry;
        contacts += e.kind == r::ReplayEventKind::contact;
        collisions += e.kind == r::ReplayEventKind::collision;
    }
    CHECK(entries == 2);  // x = 10 - 0.25 j enters |x - 5| < 1.414 at j = 15 (x = 6.25)
    CHECK(contacts == 1);
    CHECK(collisions == 2);
    for (std::size_t i = 1; i < again.size(); ++i) CHECK(again[i].tick >= again[i - 1].tick);
    CHECK(again.back().tick == 100 + 15);
}

TEST_CASE("replay: nearest person distance") {
    const r::ReplayData d = straight_pass();
    CHECK(r::nearest_person_distance(d, 0) == Approx(std::sqrt(25.25)));
    CHECK(r::nearest_person_distance(d, 50) == Approx(0.5));
    CHECK_THROWS_WITH(r::nearest_person_distance(d, 101), Catch::Contains("tick"));
    r::ReplayData empty = straight_pass(3);
    empty.people.clear();
    for (auto& t : empty.ticks) t.people.clear();
    CHECK(std::isinf(r::nearest_person_distance(empty, 1)));
}

TEST_CASE("replay data: every bad field is named") {
    auto fails_with = [](auto&& mutate, const std::string& text) {
        r::ReplayData d = straight_pass(5);
        mutate(d);
        CHECK_THROWS_WITH(d.validate(), Catch::Contains(text));
        CHECK_THROWS_AS(r::replay_html(d), emonav::Error);
    };
    fails_with([](r::ReplayData& d) { d.ticks[2].robot.yaw = NAN; }, "ticks[2].robot");
    fails_with([](r::ReplayData& d) { d.ticks[3].t = d.ticks[2].t; }, "ticks[3].t");
    fails_with([](r::ReplayData& d) { d.ticks[1].sii = 1.5; }, "ticks[1].sii");
    fails_with([](r::ReplayData& d) { d.ticks[1].collisions = 2; }, "ticks[2].collisions");
    fails_with([](r::ReplayData& d) { d.ticks[4].people.clear(); }, "ticks[4].people.size()");
    fails_with([](r::ReplayData& d) { d.ticks[0].people[0].planned_radius = -1; }, "ticks[0].people[0].planned_radius");
    fails_with([](r::ReplayData& d) { d.ticks[0].people[0].velocity.x() = INFINITY; }, "ticks[0].people[0].velocity");
    fails_with([](r::ReplayData& d) { d.ticks[1].global_plan.push_back(Vec2(NAN, 0)); }, "ticks[1].global_plan");
    fails_with([](r::ReplayData& d) { d.ticks[1].tracks.push_back({Vec2(0, 0), -0.5, {}}); }, "tracks.planned_radius");
    fails_with([](r::ReplayData& d) { d.bounds_max = Vec2(-5, 0); }, "bounds_max");
    fails_with([](r::ReplayData& d) { d.robot_radius = 0.0; }, "robot_radius");
    fails_with([](r::ReplayData& d) { d.people[0].body_radius = NAN; }, "people[0].body_radius");
    fails_with([](r::ReplayData& d) { d.safety_threshold = 2.0; }, "safety_threshold");
    fails_with([](r::ReplayData& d) { d.outlines[0][1].y() = NAN; }, "outlines[0]");
    fails_with(
        [](r::ReplayData& d) {
            d.people.push_back(d.people[0]);
            for (auto& t : d.ticks) t.people.push_back(t.people[0]);
        },
        "people[1].id");
}

TEST_CASE("replay page: one file with its data, nothing outside itself") {
    r::ReplayData d = straight_pass();
    d.name = "pass </script><!-- & \"quotes\"";
    d.summary = "a <b>summary</b>";
    const std::string html = r::replay_html(d);
    CHECK(emonav::test::external_references(html).empty());
    CHECK(html.find("Content-Security-Policy") != std::string::npos);
    CHECK(html.find("default-src 'none'") != std::string::npos);
    CHECK(html.find("{{") == std::string::npos);  // every template key filled
    CHECK(html.find("window.emonavReplay") != std::string::npos);
    // The name cannot end the data's script element early; the JSON still reads back exactly.
    const nlohmann::json j = embedded_data(html);
    CHECK(j["name"] == d.name);
    CHECK(j["summary"] == d.summary);
    CHECK(j["format"] == "emonav-replay 1");
    REQUIRE(j["t"].size() == d.ticks.size());
    CHECK(j["robot"]["x"][37].get<double>() == Approx(3.7));
    CHECK(j["people"][0]["id"] == 7);
    CHECK(j["people"][0]["emotion"] == "angry");
    CHECK(j["people"][0]["true_radius"].get<double>() == 1.5);
    CHECK(j["people"][0]["planned"].size() == d.ticks.size());
    CHECK(j["nearest"][50].get<double>() == Approx(0.5));
    CHECK(j["events"].size() == 2);
    CHECK(j["events"][0]["kind"] == "zone_entry");
    CHECK(j["events"][0]["tick"] == 36);
    CHECK(j["colours"]["angry"] == "#D55E00");
    // Nothing optional recorded: empty lists, no per-tick placeholders.
    CHECK(j["global_plans"]["paths"].empty());
    CHECK(j["tracks"].empty());
    CHECK(r::replay_html(d) == html);  // deterministic
    // External-reference detection itself.
    CHECK_FALSE(emonav::test::external_references("<img src=\"x.png\">").empty());
    CHECK_FALSE(emonav::test::external_references("<a href=\"https://example.org\">").empty());
    CHECK_FALSE(emonav::test::external_references("<style>@import 'a.css';</style>").empty());
    CHECK_FALSE(emonav::test::external_references("<script>fetch('data.json')</script>").empty());
    CHECK(emonav::test::external_references("<a href=\"#top\"><path marker-end=\"url(#arrow)\"/>").empty());
}

TEST_CASE("replay page: the optional parts, each path stored once per run of identical ticks") {
    r::ReplayData d = straight_pass(6);
    const std::vector<Vec2> plan{Vec2(0, 0), Vec2(5, 1), Vec2(10, 0)};
    for (int k = 0; k < 6; ++k) {
        if (k < 4) d.ticks[static_cast<std::size_t>(k)].global_plan = plan;
        d.ticks[static_cast<std::size_t>(k)].local_trajectory = {Pose2(0.1 * k, 0, 0), Pose2(0.1 * k + 0.5, 0.1, 0.2)};
        d.ticks[static_cast<std::size_t>(k)].tracks.push_back(
            {Vec2(5.02, 0.49), 1.0, {Vec2(5.02, 0.49), Vec2(5.1, 0.5)}});
    }
    d.ticks[5].global_plan = {Vec2(0.5, 0), Vec2(10, 0)};
    const nlohmann::json j = embedded_data(r::replay_html(d));
    CHECK(j["global_plans"]["paths"].size() == 2);  // the same plan for ticks 0-3, none at 4, a new one at 5
    CHECK(j["global_plans"]["tick_path"] == nlohmann::json({0, 0, 0, 0, -1, 1}));
    CHECK(j["global_plans"]["paths"][0] == nlohmann::json({0, 0, 5, 1, 10, 0}));
    CHECK(j["local_trajectories"]["paths"].size() == 6);
    CHECK(j["local_trajectories"]["paths"][1] == nlohmann::json({0.1, 0, 0, 0.6, 0.1, 0.2}));
    REQUIRE(j["tracks"].size() == 6);
    CHECK(j["tracks"][2][0] == nlohmann::json({5.02, 0.49, 1, {5.02, 0.49, 5.1, 0.5}}));
}

TEST_CASE("replay page: plans and trajectories keep the points needed to draw them within 1 mm") {
    r::ReplayData d = straight_pass(2);
    // A straight trajectory sampled every 2 cm, and an arc of radius 5 m sampled every 2 cm (the DWA's
    // 35 poses at 0.4 m/s and 0.08 rad/s).
    for (int i = 0; i <= 34; ++i) d.ticks[0].local_trajectory.push_back(Pose2(0.02 * i, 0.0, 0.0));
    std::vector<Vec2> arc;
    for (int i = 0; i <= 34; ++i) arc.push_back(5.0 * Vec2(std::sin(0.004 * i), 1.0 - std::cos(0.004 * i)));
    for (const Vec2& p : arc) d.ticks[1].local_trajectory.push_back(Pose2(p, 0.0));
    d.ticks[1].global_plan = arc;
    const nlohmann::json j = embedded_data(r::replay_html(d));
    const nlohmann::json& straight = j["local_trajectories"]["paths"][0];
    CHECK(straight == nlohmann::json({0, 0, 0, 0.68, 0, 0}));  // the ends only
    const nlohmann::json& curved = j["local_trajectories"]["paths"][1];
    CHECK(curved.size() % 3 == 0);
    CHECK(curved.size() / 3 < 12);  // of 35 poses
    CHECK(j["global_plans"]["paths"][0].size() == 2 * (curved.size() / 3));
    // Every pose left out is within 1 mm (and the rounding to mm) of the polyline drawn.
    std::vector<Vec2> kept;
    for (std::size_t i = 0; i + 2 < curved.size(); i += 3)
        kept.emplace_back(curved[i].get<double>(), curved[i + 1].get<double>());
    for (const Vec2& p : arc) {
        double best = 1e9;
        for (std::size_t i = 0; i + 1 < kept.size(); ++i) {
            const Vec2 ab = kept[i + 1] - kept[i];
            const double u = std::clamp((p - kept[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
            best = std::min(best, (kept[i] + ab * u - p).norm());
        }
        CHECK(best <= 1.0e-3 + 1.0e-3);
    }
}

TEST_CASE("episode index: summary rows with relative links only") {
    const std::vector<std::string> header{"scenario", "max SII"};
    const std::string html = r::episode_index_html(
        "runs & <checks>", "two episodes", header,
        {{{"a", "0.100"}, {{"replay", "a/replay.html"}}}, {{"b c", "0.2"}, {{"replay", "b c/replay.html"}}}});
    CHECK(html.find("runs &amp; &lt;checks&gt;") != std::string::npos);
    CHECK(html.find("<a href=\"a/replay.html\">replay</a>") != std::string::npos);
    CHECK(html.find("<a href=\"b%20c/replay.html\">") != std::string::npos);
    CHECK(html.find("<td>0.100</td>") != std::string::npos);
    CHECK(html.find("default-src 'none'") != std::string::npos);
    for (const char* bad : {"http://example.org/x.html", "/etc/passwd", "../up.html", "a/../../b", "C:\\x", ""})
        CHECK_THROWS_WITH(r::episode_index_html("t", "", header, {{{"a", "b"}, {{"replay", bad}}}}),
                          Catch::Contains("relative path"));
    CHECK_THROWS_WITH(r::episode_index_html("t", "", header, {{{"a"}, {}}}), Catch::Contains("rows[0].cells.size()"));
}
