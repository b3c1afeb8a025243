#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "emonav/proxemics.hpp"

using namespace emonav::proxemics;

TEST_CASE("Policy radius table per emotion and age") {
    const ProxemicsPolicy policy;  // the documented defaults (docs/proxemics.md)
    struct Row {
        Emotion emotion;
        AgeGroup age;
        double radius;
    };
    const Row table[] = {
        {Emotion::happy, AgeGroup::adult, 0.50},   {Emotion::neutral, AgeGroup::adult, 1.00},
        {Emotion::angry, AgeGroup::adult, 1.50},   {Emotion::unknown, AgeGroup::adult, 1.00},
        {Emotion::happy, AgeGroup::child, 1.00},   {Emotion::neutral, AgeGroup::child, 1.25},
        {Emotion::angry, AgeGroup::child, 1.75},   {Emotion::unknown, AgeGroup::child, 1.25},
        {Emotion::happy, AgeGroup::elderly, 1.00}, {Emotion::neutral, AgeGroup::elderly, 1.25},
        {Emotion::angry, AgeGroup::elderly, 1.75}, {Emotion::unknown, AgeGroup::elderly, 1.25},
    };
    for (const Row& row : table) {
        INFO(to_string(row.emotion) << " " << to_string(row.age));
        CHECK(policy.radius(row.emotion, 1.0, row.age) == Approx(row.radius).margin(1e-12));
        Person p;
        p.emotion = row.emotion;
        p.age = row.age;
        CHECK(policy.radius(p) == Approx(row.radius).margin(1e-12));
    }
    CHECK(policy.safety_distance() == Approx(0.50));
    CHECK(policy.max_radius() == Approx(1.75));
}

TEST_CASE("Policy never goes below the physical safety distance") {
    ProxemicsParams p;
    p.body_radius = 0.30;  // CrowdNav's human radius: robot 0.30 + body 0.30 = 0.60 m
    const ProxemicsPolicy policy(p);
    CHECK(policy.radius(Emotion::happy) == Approx(0.60));
    CHECK(policy.radius(Emotion::neutral) == Approx(1.00));
    p.happy_radius = 0.1;
    p.body_radius = 0.25;
    const ProxemicsPolicy tiny(p);
    CHECK(tiny.radius(Emotion::happy) == Approx(0.55));
    CHECK(tiny.radius(Affect{1.0, 1.0}) == Approx(0.55));
    // The age minimum and extra still apply on top of the floor's inputs.
    CHECK(tiny.radius(Emotion::happy, 1.0, AgeGroup::child) == Approx(1.0));
}

TEST_CASE("Policy confidence below the threshold blends toward neutral") {
    const ProxemicsPolicy policy;  // threshold 0.5
    CHECK(policy.radius(Emotion::angry, 1.0) == Approx(1.5));
    CHECK(policy.radius(Emotion::angry, 0.5) == Approx(1.5));
    CHECK(policy.radius(Emotion::angry, 0.25) == Approx(1.25));
    CHECK(policy.radius(Emotion::angry, 0.0) == Approx(1.0));
    CHECK(policy.radius(Emotion::happy, 0.25) == Approx(0.75));
    CHECK(policy.radius(Emotion::happy, 0.0) == Approx(1.0));
    CHECK(policy.radius(Emotion::neutral, 0.1) == Approx(1.0));
    CHECK(policy.radius(Emotion::unknown, 0.0) == Approx(1.0));
    // Blend then age: a low-confidence happy child.
    CHECK(policy.radius(Emotion::happy, 0.25, AgeGroup::child) == Approx(1.0));
    CHECK(policy.radius(Emotion::angry, 0.25, AgeGroup::elderly) == Approx(1.5));
    // Continuous and monotone in confidence for every emotion.
    for (Emotion e : {Emotion::happy, Emotion::neutral, Emotion::angry}) {
        double previous = policy.radius(e, 0.0);
        for (int i = 1; i <= 100; ++i) {
            const double r = policy.radius(e, i / 100.0);
            CHECK(std::abs(r - previous) <= 0.5 / 50.0 + 1e-12);
            if (e == Emotion::angry) CHECK(r >= previous);
            if (e == Emotion::happy) CHECK(r <= previous);
            previous = r;
        }
    }
    ProxemicsParams off;
    off.confidence_threshold = 0.0;
    CHECK(ProxemicsPolicy(off).radius(Emotion::angry, 0.0) == Approx(1.5));
}

TEST_CASE("Policy continuous affect form reproduces the paper anchors") {
    const ProxemicsPolicy policy;
    CHECK(policy.radius(kHappyAffect) == Approx(0.5));
    CHECK(policy.radius(kNeutralAffect) == Approx(1.0));
    CHECK(policy.radius(kAngryAffect) == Approx(1.5));
    CHECK(policy.affect_emotion_radius({0.5, 1.0}) == Approx(0.75));
    CHECK(policy.affect_emotion_radius({-1.0, 0.0}) == Approx(1.25));
    CHECK(policy.affect_emotion_radius({-1.0, -1.0}) == Approx(1.0));  // calm: no change from neutral
    CHECK(policy.affect_emotion_radius({0.0, 0.7}) == Approx(1.0));
    // Continuity across valence 0 and monotonicity, on a grid.
    for (int ia = -10; ia <= 10; ++ia) {
        const double a = ia / 10.0;
        CHECK(policy.affect_emotion_radius({1e-12, a}) == Approx(policy.affect_emotion_radius({-1e-12, a})));
        double previous = policy.affect_emotion_radius({-1.0, a});
        for (int iv = -19; iv <= 20; ++iv) {
            const double r = policy.affect_emotion_radius({iv / 20.0, a});
            CHECK(r <= previous + 1e-12);  // more pleasant -> smaller zone
            previous = r;
        }
    }
    for (int iv = -10; iv <= 10; ++iv) {
        const double v = iv / 10.0;
        double previous = policy.affect_emotion_radius({v, -1.0});
        for (int ia = -9; ia <= 10; ++ia) {
            const double r = policy.affect_emotion_radius({v, ia / 10.0});
            // Arousal strengthens whichever way valence points: away from neutral.
            CHECK(std::abs(r - 1.0) >= std::abs(previous - 1.0) - 1e-12);
            previous = r;
        }
    }
    // Same age and confidence rules as the labels.
    CHECK(policy.radius(kHappyAffect, 1.0, AgeGroup::child) ==
          Approx(policy.radius(Emotion::happy, 1.0, AgeGroup::child)));
    CHECK(policy.radius(kAngryAffect, 0.25) == Approx(policy.radius(Emotion::angry, 0.25)));
}

TEST_CASE("Policy rejects bad parameters and inputs") {
    const auto bad = [](auto mutate, const char* field) {
        ProxemicsParams p;
        mutate(p);
        INFO(field);
        CHECK_THROWS_AS(p.validate(), emonav::Error);
        CHECK_THROWS_WITH(ProxemicsPolicy(p), Catch::Contains(field) && Catch::Contains("ProxemicsParams"));
    };
    bad([](ProxemicsParams& p) { p.happy_radius = -0.5; }, "happy_radius");
    bad([](ProxemicsParams& p) { p.neutral_radius = 0.0; }, "neutral_radius");
    bad([](ProxemicsParams& p) { p.angry_radius = std::nan(""); }, "angry_radius");
    bad([](ProxemicsParams& p) { p.child_extra = -0.1; }, "child_extra");
    bad([](ProxemicsParams& p) { p.elderly_extra = std::numeric_limits<double>::infinity(); }, "elderly_extra");
    bad([](ProxemicsParams& p) { p.child_min_radius = -1.0; }, "child_min_radius");
    bad([](ProxemicsParams& p) { p.elderly_min_radius = -1.0; }, "elderly_min_radius");
    bad([](ProxemicsParams& p) { p.confidence_threshold = 1.5; }, "confidence_threshold");
    bad([](ProxemicsParams& p) { p.robot_radius = -0.3; }, "robot_radius");
    bad([](ProxemicsParams& p) { p.body_radius = -0.2; }, "body_radius");
    const ProxemicsPolicy policy;
    CHECK_THROWS_WITH(policy.radius(Emotion::happy, 1.5), Catch::Contains("emotion_confidence"));
    CHECK_THROWS_WITH(policy.radius(Emotion::happy, std::nan("")), Catch::Contains("emotion_confidence"));
    CHECK_THROWS_WITH(policy.radius(Affect{1.5, 0.0}), Catch::Contains("valence"));
    CHECK_THROWS_WITH(policy.radius(Affect{0.0, std::nan("")}), Catch::Contains("arousal"));
    CHECK_NOTHROW(ProxemicsParams{}.validate());
}
