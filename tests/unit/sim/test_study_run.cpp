// Small real studies: results independent of the number of threads, and the direction of the paper's
// claims on a 30-episode run.
#include <catch2/catch.hpp>

#include <atomic>

#include "emonav_harness/study_analysis.hpp"
#include "emonav_harness/study_generator.hpp"

using namespace emonav;
using sim::StudyConditionKind;

TEST_CASE("study run: episodes.csv is identical for 1 and 2 jobs") {
    sim::StudyConfig c;
    c.episodes = 5;
    c.seed = 11;
    c.accuracies = {1.0, 0.6};
    sim::StudyRunOptions one, two;
    one.jobs = 1;
    two.jobs = 2;
    std::atomic<std::size_t> last{0}, calls{0};
    two.progress = [&](std::size_t done, std::size_t total) {
        CHECK(total == 15u);
        CHECK(done > last.load());
        last = done;
        ++calls;
    };
    const auto a = sim::run_study(c, one);
    const auto b = sim::run_study(c, two);
    REQUIRE(a.size() == 15u);  // 5 episodes x (aware, blind, noisy 0.6)
    CHECK(calls == 15u);
    CHECK(sim::study_csv(a) == sim::study_csv(b));
    // A neutral person has the same zone whether the robot knows the emotion or not: aware and blind
    // episodes are identical.
    int neutral = 0;
    for (std::size_t i = 0; i + 1 < a.size(); i += 3)
        if (a[i].emotion == proxemics::Emotion::neutral) {
            ++neutral;
            CHECK(a[i].max_sii == a[i + 1].max_sii);
            CHECK(a[i].path_length_m == a[i + 1].path_length_m);
            CHECK(a[i].time_s == a[i + 1].time_s);
        }
    CHECK(neutral > 0);
    // Row order: episode-major, conditions in StudyConfig::conditions() order.
    for (std::size_t i = 0; i < a.size(); ++i) {
        CHECK(a[i].episode == static_cast<int>(i / 3));
        CHECK(a[i].condition == c.conditions()[i % 3].kind);
    }
}

TEST_CASE("study run: failures are reported as emonav::Error after every worker stopped") {
    sim::StudyConfig c;
    c.episodes = 0;
    CHECK_THROWS_AS(sim::run_study(c), Error);
    c.episodes = 4;
    c.people_source = sim::PeopleSource::detector;
    c.leg_model = "no/such/legs.forest";
    CHECK_THROWS_WITH(sim::run_study(c), Catch::Contains("no/such/legs.forest"));
    // An error raised inside a worker thread (here by the progress callback) reaches the caller.
    c.people_source = sim::PeopleSource::ground_truth;
    c.accuracies = {1.0};
    sim::StudyRunOptions opt;
    opt.jobs = 2;
    std::atomic<int> calls{0};
    opt.progress = [&](std::size_t done, std::size_t) {
        ++calls;
        if (done == 2) throw Error("stop at 2");
    };
    CHECK_THROWS_WITH(sim::run_study(c, opt), Catch::Contains("stop at 2"));
    CHECK(calls.load() <= 4);  // the other worker finishes its current item at most, then stops
}

TEST_CASE("study run: the paper's claims hold in direction on 30 episodes with standing people") {
    sim::StudyConfig c;
    c.episodes = 30;
    c.seed = 2024;
    c.accuracies = {1.0, 0.6};
    c.emotions = {proxemics::Emotion::happy, proxemics::Emotion::angry};  // about 15 episodes each
    // The paper's setting: standing people. With walkers the mean path difference of 15 happy episodes is
    // dominated by the walkers' own scatter, and the angry claim fails there (docs/study.md reports both).
    c.families = {sim::StudyFamilyParams::defaults(sim::StudyFamily::passing_standing),
                  sim::StudyFamilyParams::defaults(sim::StudyFamily::group),
                  sim::StudyFamilyParams::defaults(sim::StudyFamily::cluttered_room)};
    const auto rows = sim::run_study(c);
    const sim::StudySummary s = sim::analyse_study(rows, 1000, 1);
    const sim::StudyGroup* angry = nullptr;
    const sim::StudyGroup* happy = nullptr;
    for (const auto& g : s.emotions) {
        if (g.emotion == proxemics::Emotion::angry) angry = &g;
        if (g.emotion == proxemics::Emotion::happy) happy = &g;
    }
    REQUIRE(angry);
    REQUIRE(happy);
    const auto* aa = angry->cell(StudyConditionKind::aware);
    const auto* ab = angry->cell(StudyConditionKind::blind);
    INFO("angry: violations aware " << aa->violation_rate << " blind " << ab->violation_rate << " over "
                                    << angry->episodes);
    // Claim 1: knowing that a person is angry lowers zone violations (the 1.5 m zone) versus planning with 1.0 m.
    CHECK(aa->violation_rate < ab->violation_rate);
    CHECK(angry->comparison(StudyConditionKind::aware)->only_condition <
          angry->comparison(StudyConditionKind::aware)->only_blind);
    // Claim 2: knowing that a person is happy shortens the path (0.5 m zone) without more violations.
    const auto* hc = happy->comparison(StudyConditionKind::aware);
    INFO("happy: path diff " << hc->path_diff_m << " over " << hc->path_pairs << " pairs; violations aware "
                             << happy->cell(StudyConditionKind::aware)->violation_rate << " blind "
                             << happy->cell(StudyConditionKind::blind)->violation_rate);
    CHECK(hc->path_pairs > 0);
    CHECK(hc->path_diff_m < 0.0);
    CHECK(hc->path_hi < 0.0);  // the whole bootstrap interval
    CHECK(happy->cell(StudyConditionKind::aware)->violation_rate <=
          happy->cell(StudyConditionKind::blind)->violation_rate);
    // A recogniser of accuracy 0.6 lies between knowing and not knowing for angry people, and it is wired
    // in: some runs differ from the aware ones.
    const auto* an = angry->cell(StudyConditionKind::noisy, 0.6);
    REQUIRE(an);
    CHECK(an->violation_rate >= aa->violation_rate);
    CHECK(an->violation_rate <= ab->violation_rate);
    bool differs = false;
    for (std::size_t i = 0; i + 2 < rows.size(); i += 3) differs = differs || rows[i].max_sii != rows[i + 2].max_sii;
    CHECK(differs);
}
