#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "emonav/proxemics.hpp"

using namespace emonav::proxemics;

namespace {
std::optional<Emotion> always_angry(const Person&) { return Emotion::angry; }
}  // namespace

TEST_CASE("Proxemics params from YAML") {
    const ProxemicsParams p = proxemics_params_from_yaml(R"(
radius: {happy: 0.6, angry: 2.0}
age:
  child: {extra: 0.5}
  elderly: {min_radius: 1.2}
confidence_threshold: 0.7
body_radius: 0.25
)");
    CHECK(p.happy_radius == Approx(0.6));
    CHECK(p.neutral_radius == Approx(1.0));
    CHECK(p.angry_radius == Approx(2.0));
    CHECK(p.child_extra == Approx(0.5));
    CHECK(p.child_min_radius == Approx(1.0));
    CHECK(p.elderly_min_radius == Approx(1.2));
    CHECK(p.confidence_threshold == Approx(0.7));
    CHECK(p.body_radius == Approx(0.25));
    const ProxemicsParams empty = proxemics_params_from_yaml("");
    CHECK(empty.angry_radius == Approx(1.5));
}

TEST_CASE("Proxemics YAML errors name the key") {
    CHECK_THROWS_WITH(proxemics_params_from_yaml("radius: {sad: 0.7}", "cfg.yaml"),
                      Catch::Contains("cfg.yaml") && Catch::Contains("radius.sad"));
    CHECK_THROWS_WITH(proxemics_params_from_yaml("radius: {unknown: 0.7}"), Catch::Contains("radius.unknown"));
    CHECK_THROWS_WITH(proxemics_params_from_yaml("age: {teen: {extra: 0.1}}"), Catch::Contains("age.teen"));
    CHECK_THROWS_WITH(proxemics_params_from_yaml("age: {adult: {extra: 0.1}}"), Catch::Contains("age.adult"));
    CHECK_THROWS_WITH(proxemics_params_from_yaml("age: {child: {margin: 0.1}}"), Catch::Contains("age.child.margin"));
    CHECK_THROWS_WITH(proxemics_params_from_yaml("radius: {happy: -0.5}"), Catch::Contains("happy_radius"));
    CHECK_THROWS_WITH(proxemics_params_from_yaml("radius: {happy: wide}"), Catch::Contains("radius.happy"));
    CHECK_THROWS_WITH(proxemics_params_from_yaml("robot_radiuss: 0.3"), Catch::Contains("robot_radiuss"));
    CHECK_THROWS_WITH(proxemics_params_from_yaml("radius: [1, 2"), Catch::Contains("malformed YAML"));
    CHECK_THROWS_WITH(proxemics_params_from_yaml("- 1\n- 2\n"), Catch::Contains("mapping"));
    CHECK_THROWS_WITH(load_proxemics_params("does/not/exist.yaml"), Catch::Contains("does/not/exist.yaml"));
}

TEST_CASE("Proxemics params load from a file") {
    const std::string path = "test_config_proxemics.yaml";
    {
        std::ofstream out(path);
        out << "radius:\n  neutral: 1.2\n";
    }
    CHECK(load_proxemics_params(path).neutral_radius == Approx(1.2));
    {
        std::ofstream out(path);
        out << "radius:\n  furious: 2.0\n";
    }
    CHECK_THROWS_WITH(load_proxemics_params(path), Catch::Contains(path) && Catch::Contains("radius.furious"));
    std::remove(path.c_str());
}

TEST_CASE("Emotion source from YAML") {
    auto known = emotion_source_from_yaml("type: known", always_angry);
    CHECK(known->name() == "known");
    auto unknown = emotion_source_from_yaml("type: unknown", nullptr);
    CHECK(unknown->name() == "unknown");
    auto noisy = emotion_source_from_yaml("type: noisy\naccuracy: 0.9\nseed: 5\nmode: sticky\n", always_angry);
    CHECK(noisy->name() == "noisy");
    CHECK(dynamic_cast<NoisyEmotionSource&>(*noisy).mode() == NoiseMode::sticky);
    CHECK(dynamic_cast<NoisyEmotionSource&>(*noisy).matrix().p[2][2] == Approx(0.9));
    auto matrix = emotion_source_from_yaml(
        "type: noisy\nmatrix: {happy: [1, 0, 0], neutral: [0, 1, 0], angry: [0.5, 0, 0.5]}\n", always_angry);
    CHECK(dynamic_cast<NoisyEmotionSource&>(*matrix).matrix().p[2][0] == Approx(0.5));
    std::vector<Person> people(1);
    matrix->annotate(people, 0.0);
    CHECK(people[0].emotion != Emotion::neutral);
}

TEST_CASE("Emotion source YAML errors name the key") {
    CHECK_THROWS_WITH(emotion_source_from_yaml("type: psychic", always_angry, "src.yaml"),
                      Catch::Contains("src.yaml") && Catch::Contains("type") && Catch::Contains("psychic"));
    CHECK_THROWS_WITH(emotion_source_from_yaml("type: noisy\naccuracy: 0.8\nmode: always", always_angry),
                      Catch::Contains("mode") && Catch::Contains("always"));
    CHECK_THROWS_WITH(emotion_source_from_yaml("type: noisy\naccuracy: 1.8", always_angry),
                      Catch::Contains("accuracy"));
    CHECK_THROWS_WITH(emotion_source_from_yaml("type: noisy", always_angry), Catch::Contains("accuracy"));
    CHECK_THROWS_WITH(emotion_source_from_yaml(
                          "type: noisy\nmatrix: {happy: [1, 0, 0], neutral: [0, 1, 0], calm: [0, 0, 1]}", always_angry),
                      Catch::Contains("matrix.calm"));
    CHECK_THROWS_WITH(
        emotion_source_from_yaml("type: noisy\nmatrix: {happy: [1, 0, 0], neutral: [0, 1, 0], angry: [0, 0, 0.5]}",
                                 always_angry),
        Catch::Contains("row angry"));
    CHECK_THROWS_WITH(emotion_source_from_yaml("type: noisy\nmatrix: {happy: [1, 0, 0]}", always_angry),
                      Catch::Contains("row is missing"));
    CHECK_THROWS_WITH(emotion_source_from_yaml("type: noisy\naccuracy: 0.8\nseed: -3", always_angry),
                      Catch::Contains("seed"));
    CHECK_THROWS_WITH(emotion_source_from_yaml("type: known", nullptr), Catch::Contains("ground-truth"));
    CHECK_THROWS_WITH(emotion_source_from_yaml("type: unknown\nseed: 3", nullptr), Catch::Contains("seed"));
    CHECK_THROWS_WITH(emotion_source_from_yaml("accuracy: 0.3", always_angry), Catch::Contains("type"));
}
