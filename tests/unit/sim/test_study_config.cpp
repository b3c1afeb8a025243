// The study configuration: defaults, YAML reading and errors naming the file and the key; the episode
// generator: determinism, ranges, weights.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <string>

#include "emonav_harness/study_config.hpp"
#include "emonav_harness/study_generator.hpp"
#include "test_paths.hpp"

using namespace emonav;
using sim::StudyFamily;

namespace {

// The message of the emonav::Error that parsing `yaml` throws ("" when it does not throw); `yaml` follows
// a `version: 1` line unless `versioned` is false.
std::string error_of(const std::string& yaml, bool versioned = true) {
    try {
        sim::parse_study_config(versioned ? "version: 1\n" + yaml : yaml, "study.yaml");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("study config: defaults are valid and list the default conditions") {
    const sim::StudyConfig c;
    REQUIRE_NOTHROW(c.validate());
    const auto conds = c.conditions();
    REQUIRE(conds.size() == 4);
    CHECK(conds[0].label() == "aware");
    CHECK(conds[1].label() == "blind");
    CHECK(conds[2].label() == "noisy_0.85");
    CHECK(conds[3].label() == "noisy_0.6");
    CHECK(c.families.size() == sim::kStudyFamilyCount);
}

TEST_CASE("study config: YAML sets every section") {
    const sim::StudyConfig c = sim::parse_study_config(R"(
version: 1
episodes: 12
seed: 99
duration: 30
accuracies: [1.0, 0.7]
emotions: [angry, happy]
ages: {adult: 1}
walker_speed: [0.8, 1.0]
laser_noise: 0.01
people_source: ground_truth
local_planner: dwa
families:
  passing_standing: {weight: 2, lateral_offset: [0.1, 0.3]}
  group: {group_size: 3}
  crossing:
)",
                                                       "study.yaml");
    CHECK(c.episodes == 12);
    CHECK(c.seed == 99u);
    CHECK(c.duration == 30.0);
    REQUIRE(c.conditions().size() == 3);
    CHECK(c.conditions()[2].accuracy == 0.7);
    REQUIRE(c.emotions.size() == 2);
    CHECK(c.emotions[0] == proxemics::Emotion::angry);
    CHECK(c.age_weights[0] == 0.0);
    CHECK(c.age_weights[1] == 1.0);
    CHECK(c.laser_noise.lo == 0.01);
    CHECK(c.laser_noise.hi == 0.01);
    CHECK(c.local_planner == sim::LocalPlanner::dwa);
    REQUIRE(c.families.size() == 3);
    CHECK(c.families[0].family == StudyFamily::passing_standing);
    CHECK(c.families[0].weight == 2.0);
    CHECK(c.families[0].lateral_offset.hi == 0.3);
    CHECK(c.families[1].group_size.lo == 3.0);
    CHECK(c.families[2].family == StudyFamily::crossing);
    CHECK(c.families[2].width.lo == sim::StudyFamilyParams::defaults(StudyFamily::crossing).width.lo);
}

TEST_CASE("study config: errors name the file and the key") {
    const std::map<std::string, std::string> cases = {
        {"episodez: 3", "episodez"},
        {"episodes: -1", "episodes"},
        {"episodes: 2.5", "episodes"},
        {"seed: abc", "seed"},
        {"accuracies: [1.0, 1.2]", "accuracies[1]"},
        {"accuracies: []", "accuracies"},
        {"emotions: [happy, sad]", "emotions[1]"},
        {"emotions: [unknown]", "emotions[0]"},
        {"ages: {teen: 1}", "ages.teen"},
        {"ages: {child: -1}", "ages.child"},
        {"walker_speed: [1.0, 0.5]", "walker_speed"},
        {"walker_speed: [0.5, 9]", "walker_speed"},
        {"laser_noise: fast", "laser_noise"},
        {"duration: 1", "duration"},
        {"laser: sonar", "laser"},
        {"people_source: oracle", "people_source"},
        {"local_planner: teb", "local_planner"},
        {"families: {corridor: {}}", "families.corridor"},
        {"families: {crossing: {weight: -1}}", "families.crossing"},
        {"families: {crossing: {group_size: 3}}", "families.crossing.group_size"},
        {"families: {group: {width: [3, 2]}}", "families.group.width"},
        {"families: {passing_standing: {person_distance: [3, 9]}}", "person_distance"},
        {"families: {passing_standing: {weight: 0}}", "families"},
        {"bootstrap_resamples: 5", "bootstrap_resamples"},
        {"episodes: [1", "malformed YAML"},
        {"episodes: 3\nepisodes: 4", "duplicate key"},
    };
    for (const auto& [yaml, key] : cases) {
        INFO(yaml);
        const std::string msg = error_of(yaml);
        CHECK(msg.find("study.yaml") != std::string::npos);
        CHECK(msg.find(key) != std::string::npos);
    }
    CHECK_THROWS_WITH(sim::load_study_config("no/such/study.yaml"), Catch::Contains("no/such/study.yaml"));
}

TEST_CASE("study config: an empty or truncated file is an error, not the default study") {
    // Empty, blank, only comments (the default file cut inside its first comment), no version.
    CHECK(error_of("", false).find("study.yaml: <root>") != std::string::npos);
    CHECK(error_of("", false).find("empty") != std::string::npos);
    CHECK(error_of("\n\n   \n", false).find("empty") != std::string::npos);
    CHECK(error_of("# The built-in default study of `emonav study` writ", false).find("empty") != std::string::npos);
    CHECK(error_of("episodes: 12\nseed: 3\n", false).find("version = 'missing'") != std::string::npos);
    // Cut inside a flow list, or with the version of another format.
    CHECK(error_of("episodes: 12\naccuracies: [1.0, 0.8", true).find("malformed YAML") != std::string::npos);
    CHECK(error_of("version: 2\nepisodes: 12", false).find("version = '2': unsupported") != std::string::npos);
    CHECK(error_of("version: one", false).find("version") != std::string::npos);
    CHECK(error_of("version: 1\nepisodes: 12", false).empty());
    // A folder is refused like by every loader.
    CHECK_THROWS_WITH(sim::load_study_config(test::source_dir().string()), Catch::Contains("not a regular file"));
}

TEST_CASE("study generator: episodes are deterministic and independent of the generation order") {
    sim::StudyConfig c;
    const sim::StudyEpisode a = sim::generate_study_episode(c, 17);
    for (int i = 0; i < 5; ++i) (void)sim::generate_study_episode(c, i);
    const sim::StudyEpisode b = sim::generate_study_episode(c, 17);
    CHECK(a.seed == b.seed);
    CHECK(a.family == b.family);
    CHECK(a.emotion == b.emotion);
    REQUIRE(a.scenario.people.size() == b.scenario.people.size());
    for (std::size_t i = 0; i < a.scenario.people.size(); ++i)
        CHECK(a.scenario.people[i].start.position == b.scenario.people[i].start.position);
    CHECK(a.scenario.goal.position == b.scenario.goal.position);
    // Seeds depend on the study seed and the index only, and differ between episodes.
    CHECK(sim::study_episode_seed(1, 17) == a.seed);
    CHECK(sim::study_episode_seed(1, 18) != a.seed);
    CHECK(sim::study_episode_seed(2, 17) != a.seed);
    CHECK_THROWS_AS(sim::generate_study_episode(c, -1), Error);
}

TEST_CASE("study generator: draws stay within the configured ranges and weights") {
    sim::StudyConfig c;
    c.families[static_cast<std::size_t>(StudyFamily::crossing)].weight = 0.0;  // never drawn
    c.families[static_cast<std::size_t>(StudyFamily::group)].weight = 3.0;
    std::map<StudyFamily, int> families;
    std::map<proxemics::Emotion, int> emotions;
    const int n = 600;
    for (int i = 0; i < n; ++i) {
        const sim::StudyEpisode e = sim::generate_study_episode(c, i);
        REQUIRE_NOTHROW(e.scenario.validate());
        ++families[e.family];
        ++emotions[e.emotion];
        const auto& f = c.families[static_cast<std::size_t>(e.family)];
        const auto& s = e.scenario;
        const double length = s.goal.position.x() - s.robot_start.position.x();
        CHECK(length >= f.length.lo);
        CHECK(length <= f.length.hi);
        CHECK(s.bounds_max.y() >= f.width.lo);
        CHECK(s.bounds_max.y() <= f.width.hi);
        CHECK(s.laser.noise_std >= c.laser_noise.lo);
        CHECK(s.laser.noise_std <= c.laser_noise.hi);
        CHECK(s.duration == c.duration);
        for (const auto& p : s.people) {
            CHECK(p.emotion == e.emotion);  // one emotion per episode
            CHECK(p.emotion_known);
        }
        const double cy = 0.5 * s.bounds_max.y();
        switch (e.family) {
            case StudyFamily::passing_standing:
            case StudyFamily::cluttered_room: {
                REQUIRE(s.people.size() == 1);
                const double off = std::abs(s.people[0].start.position.y() - cy);
                CHECK(off >= f.lateral_offset.lo - 1e-12);
                CHECK(off <= f.lateral_offset.hi + 1e-12);
                const double along = s.people[0].start.position.x() - s.robot_start.position.x();
                CHECK(along >= f.person_distance.lo);
                CHECK(along <= f.person_distance.hi);
                CHECK(s.people[0].behaviour == sim::Behaviour::standing);
                if (e.family == StudyFamily::cluttered_room) CHECK(s.furniture.size() <= 6u);
                break;
            }
            case StudyFamily::group:
                CHECK(s.people.size() >= 2u);
                CHECK(s.people.size() <= 4u);
                break;
            case StudyFamily::corridor_oncoming:
                REQUIRE(s.people.size() == 1);
                CHECK(s.people[0].behaviour == sim::Behaviour::social_force);
                CHECK(e.walker_speed > 0.0);
                break;
            case StudyFamily::crossing: FAIL("a family of weight 0 was drawn"); break;
        }
    }
    CHECK(families.count(StudyFamily::crossing) == 0);
    // Weights 1, 1, 0, 3, 1 of 6: expected 100, 100, 0, 300, 100; 5 standard deviations of slack.
    CHECK(std::abs(families[StudyFamily::group] - 300) < 5 * std::sqrt(600 * 0.5 * 0.5));
    CHECK(std::abs(families[StudyFamily::passing_standing] - 100) < 5 * std::sqrt(600 * (1.0 / 6) * (5.0 / 6)));
    for (auto em : c.emotions) CHECK(std::abs(emotions[em] - 200) < 5 * std::sqrt(600 * (1.0 / 3) * (2.0 / 3)));
}

TEST_CASE("study generator: conditions change only emotion_known") {
    const sim::StudyConfig c;
    const sim::StudyEpisode e = sim::generate_study_episode(c, 3);
    const sim::Scenario blind = sim::apply_study_condition(e, {sim::StudyConditionKind::blind, 1.0});
    const sim::Scenario noisy = sim::apply_study_condition(e, {sim::StudyConditionKind::noisy, 0.6});
    REQUIRE(blind.people.size() == e.scenario.people.size());
    for (std::size_t i = 0; i < blind.people.size(); ++i) {
        CHECK_FALSE(blind.people[i].emotion_known);
        CHECK(noisy.people[i].emotion_known);
        CHECK(blind.people[i].start.position == e.scenario.people[i].start.position);
    }
    CHECK(blind.seed == e.scenario.seed);
}

TEST_CASE("study config: the shipped example configs load and default.yaml equals the built-in study") {
    const std::filesystem::path dir = test::source_dir() / "examples/study";
    const sim::StudyConfig built_in;
    const sim::StudyConfig file = sim::load_study_config((dir / "default.yaml").string());
    CHECK(file.episodes == built_in.episodes);
    CHECK(file.seed == built_in.seed);
    CHECK(file.duration == built_in.duration);
    CHECK(file.map_resolution == built_in.map_resolution);
    CHECK(file.laser == built_in.laser);
    CHECK(file.people_source == built_in.people_source);
    CHECK(file.local_planner == built_in.local_planner);
    CHECK(file.bootstrap_resamples == built_in.bootstrap_resamples);
    CHECK(file.accuracies == built_in.accuracies);
    CHECK(file.emotions == built_in.emotions);
    CHECK(file.age_weights == built_in.age_weights);
    CHECK(file.walker_speed.lo == built_in.walker_speed.lo);
    CHECK(file.walker_speed.hi == built_in.walker_speed.hi);
    CHECK(file.laser_noise.lo == built_in.laser_noise.lo);
    CHECK(file.laser_noise.hi == built_in.laser_noise.hi);
    REQUIRE(file.families.size() == built_in.families.size());
    for (std::size_t i = 0; i < file.families.size(); ++i) {
        const auto &a = file.families[i], &b = built_in.families[i];
        INFO(sim::to_string(b.family));
        CHECK(a.family == b.family);
        CHECK(a.weight == b.weight);
        for (auto [x, y] : {std::pair{a.length, b.length},
                            {a.width, b.width},
                            {a.person_distance, b.person_distance},
                            {a.group_size, b.group_size},
                            {a.group_radius, b.group_radius},
                            {a.furniture, b.furniture},
                            {a.timing_jitter, b.timing_jitter}}) {
            CHECK(x.lo == y.lo);
            CHECK(x.hi == y.hi);
        }
        if (a.family != StudyFamily::crossing) {
            CHECK(a.lateral_offset.lo == b.lateral_offset.lo);
            CHECK(a.lateral_offset.hi == b.lateral_offset.hi);
        }
    }
    // Same config, same episodes.
    CHECK(sim::generate_study_episode(file, 5).scenario.people.front().start.position ==
          sim::generate_study_episode(built_in, 5).scenario.people.front().start.position);
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        INFO(entry.path().string());
        CHECK_NOTHROW(sim::load_study_config(entry.path().string()));
    }
}
