#pragma once
/// \file
/// The recovery ladder's timing: which rung applies while the navigator finds no way forward. The navigator
/// decides what "stuck" means and carries out each rung; the ladder only climbs and resets. See
/// docs/navigation.md ("Never freeze").

#include <cstdint>
#include <string_view>

#include "emonav/nav/navigator_params.hpp"

namespace emonav::nav {

/// A rung of the ladder.
enum class Rung : std::uint8_t {
    none,      ///< not stuck: navigate
    wait,      ///< stand still (a walker may pass)
    back_off,  ///< step away from what blocks, or turn in place when nothing in particular does
    shrink,    ///< shrink the blocking zones step by step (a deliberate, counted violation)
    blocked,   ///< nothing left to try: stop and retry now and then
};
/// "none", "wait", "back_off", "shrink", "blocked".
std::string_view to_string(Rung r);

/// Climbs wait -> back_off -> shrink -> blocked while the navigator stays stuck. A tick that is not stuck
/// acts normally (rung none) but keeps the level reached, so that a way forward that flickers does not restart
/// the ladder; only clear_time without being stuck drops it back to the bottom. Time on a rung counts stuck
/// ticks only. Plain state, no allocation; one per navigator.
class RecoveryLadder {
public:
    /// Throws emonav::Error on invalid params.
    explicit RecoveryLadder(const RecoveryParams& params = {});

    /// Advances to time `t` [s] (non-decreasing). `stuck`: no way forward this tick. `can_shrink`: some
    /// blocking zone is still above the physical-safety distance. `people_move`: what blocks is walking
    /// (when their zones are at the safety distance the ladder starts over at wait instead of blocked). Returns the
    /// rung to act on this tick (none when not stuck). When it returns shrink, shrink_due() tells whether to take a
    /// step now.
    Rung update(double t, bool stuck, bool can_shrink, bool people_move);

    /// Whether the current shrink rung should take a step at the time of the last update: at once on
    /// reaching the rung, then each time the navigator has been stuck without a break for shrink_period
    /// (a way forward that opens now and then is not shrunk further). Confirm a step with step_taken().
    bool shrink_due() const {
        return rung_ == Rung::shrink && last_t_ >= next_shrink_ &&
               (first_step_ || last_t_ - stuck_since_ >= params_.shrink_period - 1e-9);
    }
    /// Records a shrink step at the last update's time.
    void step_taken() {
        next_shrink_ = last_t_ + params_.shrink_period;
        first_step_ = false;
        stuck_since_ = last_t_;
    }
    /// The level reached (the rung a stuck tick acts on).
    Rung rung() const { return rung_; }
    /// [s] stuck time spent on the current level.
    double time_on_rung() const { return on_rung_; }
    /// Drops back to none (a new goal).
    void reset();

private:
    void enter(Rung r);

    RecoveryParams params_;
    Rung rung_ = Rung::none;
    double on_rung_ = 0.0;      // [s] stuck time on the current level
    double next_shrink_ = 0.0;  // [s] earliest time of the next shrink step
    double last_t_ = 0.0;
    double last_stuck_ = 0.0;   // [s] the last stuck tick
    double stuck_since_ = 0.0;  // [s] start of the current unbroken stuck stretch
    bool first_step_ = false;   // the shrink rung has not taken a step yet
    bool was_stuck_ = false;
    bool started_ = false;
};

}  // namespace emonav::nav

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/nav/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/nav/impl/recovery_ladder.hpp"
#endif
