// The progress lines and bar every long command prints (src/cli/progress.cpp).
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "progress.hpp"

using emonav::cli::clock_text;
using emonav::cli::Progress;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

}  // namespace

TEST_CASE("progress: clock text") {
    CHECK(clock_text(0.0) == "0:00");
    CHECK(clock_text(59.4) == "0:59");
    CHECK(clock_text(61.0) == "1:01");
    CHECK(clock_text(3725.0) == "1:02:05");
    CHECK(clock_text(-1.0) == "?");
}

TEST_CASE("progress: off a terminal, one line per 5 % and per item, each with the ETA") {
    std::ostringstream out;
    Progress p(out, false, "soak", 200.0, 0.0);  // no minimum interval between lines here
    for (int done = 1; done <= 200; ++done) p.update(done);
    const std::string text = out.str();
    CHECK(count(text, "\n") == 20);  // 5 %, 10 %, ..., 100 %
    CHECK(count(text, "ETA") == 20);
    CHECK_THAT(text, Catch::StartsWith("soak:   5%  10/200") && Catch::Contains("soak: 100%  200/200"));
    CHECK(text.find('\r') == std::string::npos);
    p.item(200.0, "episode 200 done");
    p.finish("soak: 200 episodes; outputs in out");
    CHECK_THAT(out.str(), Catch::Contains("soak: episode 200 done  [100%") &&
                              Catch::EndsWith("soak: 200 episodes; outputs in out\n"));
}

TEST_CASE("progress: off a terminal, 5 % lines wait for the minimum interval") {
    std::ostringstream out;
    Progress p(out, false, "study", 100.0, 3600.0);
    for (int done = 1; done <= 100; ++done) p.update(done);
    CHECK(out.str().empty());  // a run faster than the interval prints no percent line
    p.item(100.0, "last");
    CHECK(count(out.str(), "\n") == 1);
}

TEST_CASE("progress: on a terminal, a bar redrawn in place that the final line replaces") {
    std::ostringstream out;
    Progress p(out, true, "sim", 4.0);
    p.update(4.0);  // the last update always draws
    const std::string bar = out.str();
    CHECK_THAT(bar,
               Catch::StartsWith("\rsim [##############################] 100%  4/4") && Catch::Contains("ETA 0:00"));
    CHECK(bar.find('\n') == std::string::npos);
    p.item(4.0, "scenario d: goal reached");
    p.finish("sim: 4 scenarios; outputs in out");
    const std::string text = out.str().substr(bar.size());
    CHECK_THAT(text, Catch::StartsWith("\r\033[K") && Catch::Contains("sim: scenario d: goal reached") &&
                         Catch::EndsWith("sim: 4 scenarios; outputs in out\n"));
}
