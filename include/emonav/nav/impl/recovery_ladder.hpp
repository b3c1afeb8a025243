// Inline definitions of emonav/nav/recovery_ladder.hpp, which includes this file at its end: not for direct use.
// The recovery ladder's timing.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/nav/recovery_ladder.hpp"

namespace emonav::nav {

EMONAV_INLINE std::string_view to_string(Rung r) {
    switch (r) {
        case Rung::none: return "none";
        case Rung::wait: return "wait";
        case Rung::back_off: return "back_off";
        case Rung::shrink: return "shrink";
        case Rung::blocked: return "blocked";
    }
    return "none";
}

EMONAV_INLINE RecoveryLadder::RecoveryLadder(const RecoveryParams& params) : params_(params) { params_.validate(); }

EMONAV_INLINE void RecoveryLadder::reset() {
    rung_ = Rung::none;
    on_rung_ = 0.0;
    next_shrink_ = last_t_;
}

EMONAV_INLINE void RecoveryLadder::enter(Rung r) {
    rung_ = r;
    on_rung_ = 0.0;
    if (r == Rung::shrink) {
        next_shrink_ = last_t_;
        first_step_ = true;
    }
}

EMONAV_INLINE Rung RecoveryLadder::update(double t, bool stuck, bool can_shrink, bool people_move) {
    const double dt = started_ && t > last_t_ ? t - last_t_ : 0.0;
    started_ = true;
    last_t_ = t;
    if (!stuck) {
        was_stuck_ = false;
        if (rung_ != Rung::none && t - last_stuck_ >= params_.clear_time) reset();
        return Rung::none;
    }
    if (!was_stuck_) stuck_since_ = t;
    was_stuck_ = true;
    last_stuck_ = t;
    if (rung_ == Rung::none) {
        enter(Rung::wait);
    } else {
        on_rung_ += dt;
    }
    if (rung_ == Rung::wait && on_rung_ >= params_.wait_time)
        enter(params_.backoff_time > 0.0 ? Rung::back_off : Rung::shrink);
    if (rung_ == Rung::back_off && on_rung_ >= params_.backoff_time) enter(Rung::shrink);
    if (rung_ == Rung::shrink) {
        // Zones at the safety distance: blocked, once the last step has had its period to work; walkers who
        // block at their safety distance are waited for again (they move).
        if (!can_shrink && t >= next_shrink_) enter(people_move ? Rung::wait : Rung::blocked);
    } else if (rung_ == Rung::blocked && can_shrink) {
        enter(Rung::shrink);  // a new blocker with room to shrink (e.g. a person stepped in)
    }
    return rung_;
}

}  // namespace emonav::nav
