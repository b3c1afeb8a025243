#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <vector>

#include "emonav/proxemics.hpp"

using namespace emonav::proxemics;

namespace {

std::vector<Person> crowd(int n) {
    std::vector<Person> people(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        people[static_cast<std::size_t>(i)].id = i;
        people[static_cast<std::size_t>(i)].position = {0.1 * i, 0.0};
    }
    return people;
}

// Truth by id: id % 3 -> happy, neutral, angry.
std::optional<Emotion> truth_by_mod(const Person& p) { return static_cast<Emotion>(p.id % 3); }

}  // namespace

TEST_CASE("Known source passes the truth through") {
    KnownEmotionSource known(lookup_by_id({{1, Emotion::happy}, {2, Emotion::angry}}));
    std::vector<Person> people = crowd(4);
    known.annotate(people, 0.0);
    CHECK(people[1].emotion == Emotion::happy);
    CHECK(people[1].emotion_confidence == 1.0);
    CHECK(people[2].emotion == Emotion::angry);
    CHECK(people[0].emotion == Emotion::unknown);  // not in the table
    CHECK(people[0].emotion_confidence == 0.0);
    CHECK(people[3].position.x() == Approx(0.3));  // positions untouched
    CHECK_THROWS_AS(KnownEmotionSource(EmotionLookup{}), emonav::Error);
    CHECK_THROWS_WITH(known.annotate(people, std::nan("")), Catch::Contains("time"));
}

TEST_CASE("Unknown source never knows") {
    UnknownEmotionSource unknown;
    std::vector<Person> people = crowd(3);
    for (Person& p : people) p.emotion = Emotion::angry;
    unknown.annotate(people, 1.0);
    for (const Person& p : people) {
        CHECK(p.emotion == Emotion::unknown);
        CHECK(ProxemicsPolicy().radius(p) == Approx(1.0));
    }
}

TEST_CASE("Confusion matrix validation and posterior") {
    const ConfusionMatrix m = ConfusionMatrix::with_accuracy(0.8);
    CHECK_NOTHROW(m.validate());
    CHECK(m.p[0][0] == Approx(0.8));
    CHECK(m.p[0][2] == Approx(0.1));
    CHECK(m.posterior(Emotion::happy) == Approx(0.8));
    CHECK(m.posterior(Emotion::unknown) == 0.0);
    ConfusionMatrix bad = m;
    bad.p[1][1] = 0.7;  // row sums to 0.9
    CHECK_THROWS_WITH(bad.validate(), Catch::Contains("row neutral"));
    bad = m;
    bad.p[2][0] = -0.1;
    bad.p[2][2] = 1.0;
    CHECK_THROWS_WITH(bad.validate(), Catch::Contains("p[angry][happy]"));
    CHECK_THROWS_AS(ConfusionMatrix::with_accuracy(1.2), emonav::Error);
    CHECK_THROWS_AS(NoisyEmotionSource(truth_by_mod, bad, 1), emonav::Error);
    ConfusionMatrix skew;
    skew.p = {{{0.6, 0.4, 0.0}, {0.2, 0.8, 0.0}, {0.0, 0.3, 0.7}}};
    CHECK(skew.posterior(Emotion::neutral) == Approx(0.8 / 1.5));
}

TEST_CASE("Noisy source empirical confusion matches the matrix") {
    ConfusionMatrix m;
    m.p = {{{0.7, 0.2, 0.1}, {0.15, 0.8, 0.05}, {0.05, 0.25, 0.7}}};
    NoisyEmotionSource noisy(truth_by_mod, m, 12345u, NoiseMode::per_tick);
    std::vector<Person> people = crowd(30);
    std::array<std::array<double, 3>, 3> counts{};
    const int ticks = 2000;
    for (int t = 0; t < ticks; ++t) {
        noisy.annotate(people, 0.1 * t);
        for (const Person& p : people) {
            REQUIRE(p.emotion != Emotion::unknown);
            counts[static_cast<std::size_t>(p.id % 3)][static_cast<std::size_t>(p.emotion)] += 1.0;
            CHECK(p.emotion_confidence == Approx(m.posterior(p.emotion)));
        }
    }
    const double per_row = ticks * 10.0;  // 10 persons per true emotion
    for (std::size_t t = 0; t < 3; ++t)
        for (std::size_t r = 0; r < 3; ++r) {
            const double expected = m.p[t][r];
            const double sigma = std::sqrt(expected * (1.0 - expected) / per_row);
            INFO("true " << t << " reported " << r);
            CHECK(std::abs(counts[t][r] / per_row - expected) <= 5.0 * sigma + 1e-12);
        }
}

TEST_CASE("Noisy source is deterministic per seed") {
    const ConfusionMatrix m = ConfusionMatrix::with_accuracy(0.6);
    NoisyEmotionSource a(truth_by_mod, m, 7u), b(truth_by_mod, m, 7u), c(truth_by_mod, m, 8u);
    std::vector<Person> pa = crowd(20), pb = crowd(20), pc = crowd(20);
    int differences = 0;
    for (int t = 0; t < 50; ++t) {
        a.annotate(pa, t);
        b.annotate(pb, t);
        c.annotate(pc, t);
        for (std::size_t i = 0; i < pa.size(); ++i) {
            REQUIRE(pa[i].emotion == pb[i].emotion);
            differences += pa[i].emotion != pc[i].emotion;
        }
    }
    CHECK(differences > 0);
}

TEST_CASE("Noisy source sticky mode keeps one draw per track") {
    NoisyEmotionSource noisy(truth_by_mod, ConfusionMatrix::with_accuracy(0.5), 3u, NoiseMode::sticky);
    std::vector<Person> people = crowd(30);
    noisy.annotate(people, 0.0);
    std::vector<Emotion> first;
    for (const Person& p : people) first.push_back(p.emotion);
    int wrong = 0;
    for (std::size_t i = 0; i < people.size(); ++i) wrong += first[i] != static_cast<Emotion>(people[i].id % 3);
    CHECK(wrong > 0);  // with accuracy 0.5 some draw is wrong (seeded)
    for (int t = 1; t < 20; ++t) {
        noisy.annotate(people, t);
        for (std::size_t i = 0; i < people.size(); ++i) REQUIRE(people[i].emotion == first[i]);
    }
    // An id that disappears and comes back is drawn again; the rest keep theirs.
    std::vector<Person> without = people;
    without.erase(without.begin());
    noisy.annotate(without, 20.0);
    for (std::size_t i = 0; i < without.size(); ++i) CHECK(without[i].emotion == first[i + 1]);
    // Truth unknown -> reported unknown.
    NoisyEmotionSource none([](const Person&) { return std::optional<Emotion>{}; }, ConfusionMatrix{}, 1u);
    none.annotate(people, 21.0);
    CHECK(people[0].emotion == Emotion::unknown);
    CHECK(people[0].emotion_confidence == 0.0);
}
