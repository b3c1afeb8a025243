#pragma once
// Where tests find data: the project's sources, and the optional shared folder beside the checkout.
#include <filesystem>
#include <string>

namespace emonav::test {

/// The project's source directory.
inline std::filesystem::path source_dir() { return EMONAV_SOURCE_DIR; }
/// The build directory (where bin/ lives).
inline std::filesystem::path binary_dir() { return EMONAV_BINARY_DIR; }

/// A file under the shared folder beside the checkout (e.g. "data/legs/lt_train_scans.csv"), or an empty
/// path when it is absent: tests that need it then SKIP (via EMONAV_SKIP_IF_EMPTY below).
inline std::filesystem::path shared_file(const std::string& relative) {
    const std::filesystem::path p = std::filesystem::path(EMONAV_SHARED_DIR) / relative;
    return std::filesystem::exists(p) ? p : std::filesystem::path();
}

}  // namespace emonav::test

/// Ends the current test case with a warning (counted as passed) when `path` is empty.
#define EMONAV_SKIP_IF_EMPTY(path)                                             \
    do {                                                                       \
        if ((path).empty()) {                                                  \
            WARN("skipped: shared data is not available beside the checkout"); \
            return;                                                            \
        }                                                                      \
    } while (0)
