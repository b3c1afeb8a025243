#pragma once
// Running the built `emonav` program from a test: bounded in time (coreutils `timeout` ends it and its
// children), stdout and stderr captured, the exit status decoded. Tests skip when the CLI is not built.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_paths.hpp"

namespace emonav::test {

/// What one run of the CLI gave.
struct CliRun {
    int exit_code = -1;  ///< the program's exit status; 124 when the time limit ended it; -1 when killed
    std::string out;     ///< stdout
    std::string err;     ///< stderr
};

/// The built CLI, or an empty path when it is not built.
inline std::filesystem::path cli_program() {
    const std::filesystem::path exe = binary_dir() / "bin" / "emonav";
    return std::filesystem::exists(exe) ? exe : std::filesystem::path();
}

/// A fresh, empty scratch folder for one test under the build tree.
inline std::filesystem::path scratch_dir(const std::string& name) {
    const std::filesystem::path dir = binary_dir() / "test_tmp" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
}

/// Runs `emonav <args>` (args as shell words, quoted by the caller) in folder `cwd`, for at most
/// `seconds`; stdout and stderr go to files in `cwd` and are read back.
inline CliRun run_cli(const std::filesystem::path& cwd, const std::string& args, int seconds = 300) {
    const std::filesystem::path out = cwd / ".cli_stdout", err = cwd / ".cli_stderr";
    const std::string cmd = "cd '" + cwd.string() + "' && timeout -k 5 " + std::to_string(seconds) + " '" +
                            cli_program().string() + "' " + args + " > '" + out.string() + "' 2> '" + err.string() +
                            "'";
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_text(out);
    r.err = read_text(err);
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return r;
}

}  // namespace emonav::test

/// Ends the current test case with a warning (counted as passed) when the CLI is not built.
#define EMONAV_SKIP_WITHOUT_CLI()                               \
    do {                                                        \
        if (emonav::test::cli_program().empty()) {              \
            WARN("skipped: build the emonav_cli target first"); \
            return;                                             \
        }                                                       \
    } while (0)
