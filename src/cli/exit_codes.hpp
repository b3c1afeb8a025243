#pragma once
// The exit status of every emonav command, CLI11's own command-line errors included (docs/cli.md).
namespace emonav::cli {

/// 0: the command did what was asked (also --help and --version).
inline constexpr int kExitOk = 0;
/// 1: an error: a bad command line (unknown option, missing or malformed value), a bad input file or
/// value, an output that cannot be written, too little memory; the message is on stderr and nothing is
/// left half-written.
inline constexpr int kExitError = 1;
/// 2: the command ran to its end, but its verdict is negative: `plan` found no path (off the map, start
/// or goal in an obstacle, no path), `sim` ran a scenario whose `expect:` block failed.
inline constexpr int kExitNegative = 2;

/// The scheme in one paragraph, for every --help.
inline constexpr const char* kExitCodesHelp =
    "Exit status: 0 success; 1 error (bad command line, bad input file or value, output not writable, "
    "out of memory; message on stderr); 2 ran, negative verdict (plan: no path; sim: an expect: check failed).";

}  // namespace emonav::cli
