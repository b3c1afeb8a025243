// The recovery ladder's timing: wait -> back off -> shrink -> blocked, hysteresis, shrink steps.
#include <catch2/catch.hpp>

#include "emonav/core/error.hpp"
#include "emonav/nav/recovery_ladder.hpp"

using namespace emonav::nav;

namespace {

RecoveryParams params() {
    RecoveryParams p;
    p.wait_time = 2.0;
    p.backoff_time = 1.0;
    p.shrink_period = 0.5;
    p.clear_time = 2.0;
    return p;
}

// Ticks the ladder every 0.1 s from t0 to t1 with the same inputs; returns the last rung.
Rung run(RecoveryLadder& l, double t0, double t1, bool stuck, bool can_shrink = true, bool people_move = false) {
    Rung r = Rung::none;
    for (double t = t0; t <= t1 + 1e-9; t += 0.1) r = l.update(t, stuck, can_shrink, people_move);
    return r;
}

}  // namespace

TEST_CASE("the ladder climbs wait, back off, shrink while stuck") {
    RecoveryLadder l(params());
    CHECK(l.update(0.0, false, true, false) == Rung::none);
    CHECK(l.update(0.1, true, true, false) == Rung::wait);
    CHECK(run(l, 0.2, 2.0, true) == Rung::wait);      // 1.9 s on the rung
    CHECK(run(l, 2.1, 2.2, true) == Rung::back_off);  // 2.0 s reached at 2.1
    CHECK(run(l, 2.3, 3.0, true) == Rung::back_off);
    CHECK(run(l, 3.1, 3.2, true) == Rung::shrink);
    CHECK(l.shrink_due());  // the first step at once
    l.step_taken();
    CHECK_FALSE(l.shrink_due());
    run(l, 3.3, 3.6, true);
    CHECK_FALSE(l.shrink_due());  // 0.4 s of unbroken stuck time since the step
    run(l, 3.7, 3.8, true);
    CHECK(l.shrink_due());
}

TEST_CASE("a way forward that flickers keeps the level; only clear_time resets it") {
    RecoveryLadder l(params());
    run(l, 0.0, 2.5, true);
    REQUIRE(l.rung() == Rung::back_off);
    CHECK(l.update(2.6, false, true, false) == Rung::none);  // acts normally this tick
    CHECK(l.rung() == Rung::back_off);                       // but remembers the level
    CHECK(l.update(2.7, true, true, false) == Rung::back_off);
    run(l, 2.8, 4.0, false);  // 1.3 s clear: still remembered
    CHECK(l.rung() == Rung::back_off);
    run(l, 4.1, 4.8, false);  // 2.1 s clear: back to the bottom
    CHECK(l.rung() == Rung::none);
    CHECK(l.update(4.9, true, true, false) == Rung::wait);
}

TEST_CASE("flickering stuck ticks do not take shrink steps") {
    RecoveryLadder l(params());
    run(l, 0.0, 3.2, true);
    REQUIRE(l.rung() == Rung::shrink);
    REQUIRE(l.shrink_due());
    l.step_taken();
    for (double t = 3.3; t < 6.0; t += 0.2) {
        l.update(t, true, true, false);
        CHECK_FALSE(l.shrink_due());
        l.update(t + 0.1, false, true, false);  // a way forward every other tick
    }
}

TEST_CASE("zones at the safety distance: blocked for standing people, wait again for walkers") {
    RecoveryLadder a(params()), b(params());
    run(a, 0.0, 3.2, true, true);
    REQUIRE(a.rung() == Rung::shrink);
    a.step_taken();
    CHECK(run(a, 3.3, 3.9, true, false, false) == Rung::blocked);
    CHECK(run(a, 4.0, 4.1, true, true, false) == Rung::shrink);  // someone with room to shrink stepped in
    run(b, 0.0, 3.2, true, true);
    b.step_taken();
    CHECK(run(b, 3.3, 3.9, true, false, true) == Rung::wait);
}

TEST_CASE("no back-off rung when backoff_time is 0, and invalid params throw") {
    RecoveryParams p = params();
    p.backoff_time = 0.0;
    RecoveryLadder l(p);
    CHECK(run(l, 0.0, 2.2, true) == Rung::shrink);
    p.shrink_period = 0.0;
    CHECK_THROWS_WITH(RecoveryLadder(p), Catch::Contains("shrink_period"));
}
