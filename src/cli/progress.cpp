// Progress lines and bars of the long commands (see progress.hpp).
#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

namespace emonav::cli {

std::string clock_text(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0.0) return "?";
    const long t = std::lround(seconds);
    char buf[32];
    if (t >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
    else std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
    return buf;
}

Progress::Progress(std::ostream& out, bool terminal, std::string label, double total, double line_interval_s)
    : out_(out),
      terminal_(terminal),
      label_(std::move(label)),
      total_(total > 0.0 ? total : 1.0),
      line_interval_s_(line_interval_s),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

bool Progress::stderr_is_terminal() { return ::isatty(STDERR_FILENO) != 0; }

double Progress::elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string Progress::status(double done) const {
    const double fraction = std::clamp(done / total_, 0.0, 1.0);
    const double el = elapsed();
    // The ETA assumes the rest goes at the average pace so far; unknown before anything is done.
    const std::string eta = fraction > 0.0 ? clock_text(el / fraction * (1.0 - fraction)) : "?";
    char buf[160];
    std::snprintf(buf, sizeof buf, "%3d%%  %ld/%ld  %s elapsed, ETA %s", static_cast<int>(100.0 * fraction),
                  static_cast<long>(std::floor(std::min(done, total_) + 1e-9)),
                  static_cast<long>(std::ceil(total_ - 1e-9)), clock_text(el).c_str(), eta.c_str());
    return buf;
}

void Progress::draw(double done) {
    // The bar: redrawn in place (terminal mode only).
    const int width = 30;
    const int filled = static_cast<int>(std::clamp(done / total_, 0.0, 1.0) * width);
    out_ << "\r" << label_ << " [" << std::string(static_cast<std::size_t>(filled), '#')
         << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << status(done) << "   " << std::flush;
    bar_shown_ = true;
    last_draw_ = std::chrono::steady_clock::now();
}

void Progress::update(double done) {
    if (terminal_) {
        if (std::chrono::steady_clock::now() - last_draw_ >= std::chrono::milliseconds(100) || done >= total_)
            draw(done);
        return;
    }
    const int step = static_cast<int>(std::floor(std::clamp(done / total_, 0.0, 1.0) * 20.0 + 1e-9));  // 5 % steps
    const auto now = std::chrono::steady_clock::now();
    if (step > last_step_ && std::chrono::duration<double>(now - last_draw_).count() >= line_interval_s_) {
        last_step_ = step;
        last_draw_ = now;
        out_ << label_ << ": " << status(done) << "\n" << std::flush;
    }
}

void Progress::item(double done, std::string_view text) {
    if (terminal_ && bar_shown_) out_ << "\r\033[K";
    out_ << label_ << ": " << text << "  [" << status(done) << "]\n";
    if (!terminal_) last_draw_ = std::chrono::steady_clock::now();
    last_step_ = std::max(last_step_, static_cast<int>(std::floor(std::clamp(done / total_, 0.0, 1.0) * 20.0 + 1e-9)));
    bar_shown_ = false;
    if (terminal_ && done < total_) draw(done);
    out_ << std::flush;
}

void Progress::finish(std::string_view text) {
    if (terminal_ && bar_shown_) out_ << "\r\033[K";
    bar_shown_ = false;
    out_ << text << "\n" << std::flush;
}

}  // namespace emonav::cli
