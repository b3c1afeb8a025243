#pragma once
// Progress of a long command (sim, study, soak) on stderr, the same for every command:
// - on a terminal, one bar redrawn in place: "study [#####     ] 40/100  0:12 elapsed, ETA 0:18";
// - off a terminal (a log, a pipe, CI), a line per finished item when the caller reports items, and a line
//   whenever another 5 % of the work is done (at most one per 5 s, so short runs stay quiet), each with the
//   elapsed time and the ETA;
// - at the end, a last line the caller writes (where the outputs are).
#include <chrono>
#include <iosfwd>
#include <string>
#include <string_view>

namespace emonav::cli {

/// "m:ss" (or "h:mm:ss") of a duration in seconds; "?" for a negative or non-finite one.
std::string clock_text(double seconds);

/// Progress of `total` units of work (episodes, scenarios) for one command. Not thread-safe: call it from
/// one thread (or under the caller's lock).
class Progress {
public:
    /// `label` starts every line ("sim", "study", "soak"); `terminal` selects the bar, otherwise lines.
    /// `total` must be > 0. `line_interval_s`: off a terminal, the least time between two 5 % lines [s].
    Progress(std::ostream& out, bool terminal, std::string label, double total, double line_interval_s = 5.0);
    /// True when stderr is a terminal.
    static bool stderr_is_terminal();

    /// Reports `done` units finished (0 <= done <= total; fractions allowed, e.g. 2.5 scenarios). On a
    /// terminal the bar is redrawn at most every 0.1 s; off one a line is printed when another 5 % of the
    /// total is done and line_interval_s has passed since the last line.
    void update(double done);
    /// Prints one line about a finished item ("sim: 2/5 angry_known: goal reached"), with the progress so
    /// far, then redraws the bar on a terminal. `done` is the units finished with this item.
    void item(double done, std::string_view text);
    /// Ends the bar and prints `text` (e.g. "sim: 5 scenarios in 0:41; outputs in out/paper") on its own line.
    void finish(std::string_view text);
    /// Seconds since construction.
    double elapsed() const;

private:
    std::string status(double done) const;  // "40/100  0:12 elapsed, ETA 0:18"
    void draw(double done);

    std::ostream& out_;
    bool terminal_;
    std::string label_;
    double total_;
    double line_interval_s_;
    std::chrono::steady_clock::time_point start_;
    std::chrono::steady_clock::time_point last_draw_;
    int last_step_ = 0;       // lines mode: the last 5 % step printed
    bool bar_shown_ = false;  // terminal mode: a bar is on the current line
};

}  // namespace emonav::cli
