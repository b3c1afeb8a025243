// The memory estimate against the measured peak resident memory of a real `emonav sim` run (Release
// builds only: the sanitizers multiply the memory).
#include <catch2/catch.hpp>

#include <sys/resource.h>

#include <string>

#include "cli_run.hpp"
#include "emonav/sim/memory_estimate.hpp"
#include "emonav/sim/scenario.hpp"
#include "scenario_files.hpp"

namespace fs = std::filesystem;

TEST_CASE("memory estimate: within 10 % above and 40 % below the measured peak of a 150 m world") {
    EMONAV_SKIP_WITHOUT_CLI();
#if defined(__SANITIZE_ADDRESS__)
    WARN("skipped: AddressSanitizer changes the memory use");
    return;
#endif
    const fs::path dir = emonav::test::scratch_dir("cli_sim_memory_measured");
    emonav::test::write_text(dir / "wide.yaml",
                             "name: wide\nduration: 0.5\nworld:\n  bounds: [0, 0, 150, 150]\n"
                             "robot:\n  start: [1, 1, 0]\n  goal: [149, 149]\n");
    const auto sc = emonav::sim::load_scenario((dir / "wide.yaml").string());
    const double estimate = emonav::sim::estimate_episode_memory(sc, emonav::sim::RunnerParams{}).total_bytes();
    // The only child of this test case: its peak is RUSAGE_CHILDREN's maximum.
    const auto r = emonav::test::run_cli(dir, "sim wide.yaml --out out " + std::string(emonav::test::kFastLoop), 120);
    REQUIRE(r.exit_code == 0);
    rusage usage{};
    REQUIRE(getrusage(RUSAGE_CHILDREN, &usage) == 0);
    const double peak = static_cast<double>(usage.ru_maxrss) * 1024.0;  // kB on Linux
    INFO("estimate " << estimate / 1048576.0 << " MiB, measured peak " << peak / 1048576.0 << " MiB");
    CHECK(peak <= 1.10 * estimate);
    CHECK(peak >= 0.60 * estimate);
}
