#include <catch2/catch.hpp>

#include <chrono>

#include <cmath>
#include <map>
#include <random>

#include "emonav/perception/detail/hungarian.hpp"
#include "emonav/perception/people_tracker.hpp"

using namespace emonav;
using namespace emonav::perception;

namespace {
struct Walker {
    core::Vec2 start;
    core::Vec2 velocity;
    double phase;
};

/// The two legs of a walker at time t: feet swing +-0.15 m along the walking direction, 0.1 m to the sides.
void legs_of(const Walker& w, double t, std::vector<core::Vec2>& out) {
    const core::Vec2 c = w.start + w.velocity * t;
    const core::Vec2 fwd = w.velocity.normalized();
    const core::Vec2 side(-fwd.y(), fwd.x());
    const double s = 0.15 * std::sin(2.0 * core::kPi * 0.9 * t + w.phase);
    out.push_back(c + s * fwd + 0.1 * side);
    out.push_back(c - s * fwd - 0.1 * side);
}
}  // namespace

TEST_CASE("hungarian equals brute force on small matrices") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 10.0);
    perception::detail::Hungarian h;
    std::vector<int> a;
    for (int trial = 0; trial < 200; ++trial) {
        const std::size_t rows = 1 + static_cast<std::size_t>(trial % 5),
                          cols = 1 + static_cast<std::size_t>((trial / 5) % 5);
        std::vector<double> c(rows * cols);
        for (auto& v : c) v = std::floor(u(rng));  // integers: ties happen
        const double got = h.solve(c, rows, cols, a);
        // Brute force over permutations of the larger side.
        const std::size_t n = std::max(rows, cols);
        std::vector<std::size_t> perm(n);
        for (std::size_t i = 0; i < n; ++i) perm[i] = i;
        double best = 1e18;
        do {
            double s = 0.0;
            for (std::size_t i = 0; i < rows; ++i)
                if (perm[i] < cols) s += c[i * cols + perm[i]];
            // Only count complete assignments of the smaller side.
            std::size_t assigned = 0;
            for (std::size_t i = 0; i < rows; ++i) assigned += perm[i] < cols;
            if (assigned == std::min(rows, cols)) best = std::min(best, s);
        } while (std::next_permutation(perm.begin(), perm.end()));
        CHECK(got == Approx(best));
        double check = 0.0;
        std::vector<int> used(cols, 0);
        std::size_t assigned = 0;
        for (std::size_t i = 0; i < rows; ++i) {
            if (a[i] < 0) continue;
            CHECK(used[static_cast<std::size_t>(a[i])] == 0);
            used[static_cast<std::size_t>(a[i])] = 1;
            check += c[i * cols + static_cast<std::size_t>(a[i])];
            ++assigned;
        }
        CHECK(assigned == std::min(rows, cols));
        CHECK(check == Approx(got));
    }
}

TEST_CASE("tracker keeps identities when two people pass at 0.6 m") {
    // Two people walk toward each other on parallel lines 0.6 m apart at 1.2 m/s; legs are detected with
    // 1 cm noise and 10 percent of leg detections missing.
    for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
        std::mt19937 rng(seed);
        std::normal_distribution<double> noise(0.0, 0.01);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const std::vector<Walker> walkers = {{{-4.0, 0.3}, {1.2, 0.0}, 0.0}, {{4.0, -0.3}, {-1.2, 0.0}, 1.3}};
        PeopleTracker tracker;
        std::vector<LegCandidate> legs;
        std::vector<core::Vec2> truth;
        std::map<int, int> id_of_walker;  // walker -> track id
        const double dt = 0.1;
        int switches = 0;
        for (int k = 0; k <= 66; ++k) {
            const double t = k * dt;
            legs.clear();
            for (const auto& w : walkers) {
                truth.clear();
                legs_of(w, t, truth);
                for (const auto& p : truth)
                    if (u(rng) > 0.1) legs.push_back({p + core::Vec2(noise(rng), noise(rng)), 0.9f, 0, 0, 5});
            }
            const auto& people = tracker.update(legs, t);
            if (k < 10) continue;
            REQUIRE(people.size() == 2);
            for (int w = 0; w < 2; ++w) {
                const auto& wk = walkers[static_cast<std::size_t>(w)];
                const core::Vec2 c = wk.start + wk.velocity * t;
                // The track nearest to the true centre.
                const auto* best = &people[0];
                for (const auto& p : people)
                    if ((p.position - c).norm() < (best->position - c).norm()) best = &p;
                CHECK((best->position - c).norm() < 0.25);
                if (!id_of_walker.count(w)) id_of_walker[w] = best->id;
                if (id_of_walker[w] != best->id) {
                    ++switches;
                    id_of_walker[w] = best->id;
                }
                if (k > 20) CHECK((best->velocity - wk.velocity).norm() < 0.35);
                CHECK(best->track_confidence > 0.0);
                CHECK(best->emotion == proxemics::Emotion::unknown);
            }
        }
        INFO("seed " << seed);
        CHECK(switches == 0);
        CHECK(id_of_walker[0] != id_of_walker[1]);
    }
}

TEST_CASE("tracker confirms after hits and deletes lost tracks") {
    PeopleTrackerParams p;
    p.confirm_hits = 3;
    p.max_missed_time = 0.5;
    PeopleTracker tracker(p);
    const std::vector<LegCandidate> pair = {{{2.0, 0.1}, 0.9f, 0, 0, 5}, {{2.0, -0.1}, 0.9f, 0, 0, 5}};
    CHECK(tracker.update(pair, 0.0).empty());
    CHECK(tracker.tracks().size() == 1);
    CHECK(tracker.update(pair, 0.1).empty());
    REQUIRE(tracker.update(pair, 0.2).size() == 1);
    CHECK(tracker.people()[0].position.isApprox(core::Vec2(2.0, 0.0), 1e-6));
    CHECK(tracker.people()[0].velocity.norm() < 1e-6);
    // Coasting while unobserved, then deleted.
    CHECK(tracker.update({}, 0.5).size() == 1);
    CHECK(tracker.update({}, 0.8).empty());
    CHECK(tracker.tracks().empty());
    // A new person gets a new id.
    tracker.update(pair, 0.9);
    CHECK(tracker.tracks().at(0).id == 1);
}

TEST_CASE("tracker ignores weak legs single legs and far pairs") {
    PeopleTracker tracker;
    std::vector<LegCandidate> weak = {{{2.0, 0.1}, 0.3f, 0, 0, 5}, {{2.0, -0.1}, 0.3f, 0, 0, 5}};
    std::vector<LegCandidate> single = {{{2.0, 0.1}, 0.95f, 0, 0, 5}};
    std::vector<LegCandidate> far = {{{2.0, 0.5}, 0.95f, 0, 0, 5}, {{2.0, -0.5}, 0.95f, 0, 0, 5}};
    double t = 0.0;
    for (int k = 0; k < 5; ++k, t += 0.1) tracker.update(weak, t);
    for (int k = 0; k < 5; ++k, t += 0.1) tracker.update(single, t);
    for (int k = 0; k < 5; ++k, t += 0.1) tracker.update(far, t);
    CHECK(tracker.tracks().empty());
    PeopleTrackerParams p;
    p.single_leg_birth = true;
    PeopleTracker t2(p);
    for (int k = 0; k < 3; ++k) t2.update(single, 0.1 * k);
    CHECK(t2.people().size() == 1);
}

TEST_CASE("tracker estimates a constant velocity") {
    PeopleTracker tracker;
    const Walker w{{0.0, 0.0}, {0.6, -0.8}, 0.0};
    std::vector<LegCandidate> legs;
    std::vector<core::Vec2> pts;
    for (int k = 0; k < 60; ++k) {
        const double t = k / 7.5;  // leg_tracker's 7.5 Hz
        pts.clear();
        legs_of(w, t, pts);
        legs.clear();
        for (const auto& q : pts) legs.push_back({q, 0.8f, 0, 0, 4});
        tracker.update(legs, t);
    }
    REQUIRE(tracker.people().size() == 1);
    CHECK((tracker.people()[0].velocity - w.velocity).norm() < 0.15);
    CHECK(tracker.people()[0].track_confidence > 0.5);
}

TEST_CASE("tracker rejects misuse") {
    PeopleTracker tracker;
    tracker.update({}, 1.0);
    CHECK_THROWS_WITH(tracker.update({}, 0.5), Catch::Contains("earlier than the previous"));
    CHECK_THROWS_AS(tracker.update({}, NAN), Error);
    std::vector<LegCandidate> bad = {{{NAN, 0.0}, 0.9f, 0, 0, 3}};
    CHECK_THROWS_AS(tracker.update(bad, 2.0), Error);
    PeopleTrackerParams p;
    p.gate = 0.0;
    CHECK_THROWS_WITH(PeopleTracker(p), Catch::Contains("PeopleTrackerParams: gate = 0"));
    p = {};
    p.confirm_hits = 0;
    CHECK_THROWS_AS(p.validate(), Error);
}

TEST_CASE("tracker bounds its work on thousands of leg candidates") {
    // Found by fuzz/fuzz_scan.cpp: a 262144-beam scan gave tens of thousands of candidates and the
    // greedy birth pairing (cubic in the legs) ran for minutes. Legs beyond max_legs are ignored and counted.
    emonav::perception::PeopleTracker tracker;
    std::vector<emonav::perception::LegCandidate> legs;
    for (int i = 0; i < 20000; ++i) {
        emonav::perception::LegCandidate c;
        c.position = emonav::core::Vec2(0.01 * i, 0.3 * (i % 2));
        c.probability = 0.9f;
        legs.push_back(c);
    }
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 3; ++k) tracker.update(legs, 0.1 * k);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK(seconds < 5.0);
    CHECK(tracker.dropped_legs() == 20000 - 256);
    CHECK(tracker.tracks().size() <= 256);
    emonav::perception::PeopleTrackerParams p;
    p.max_legs = 1;
    CHECK_THROWS_WITH(p.validate(), Catch::Contains("max_legs"));
    // Below the limit nothing is dropped.
    emonav::perception::PeopleTracker small;
    legs.resize(10);
    small.update(legs, 0.0);
    CHECK(small.dropped_legs() == 0);
}
