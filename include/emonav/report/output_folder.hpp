#pragma once
/// \file
/// The one rule for the folders emonav's commands write their results into (`emonav sim --out`,
/// `emonav study --out`, `emonav soak --out`): the results of one run are never mixed with another's.
///
/// - A folder that does not exist is created (with its parents).
/// - An empty folder is used.
/// - A folder that holds only what an earlier emonav run wrote there is replaced whole. emonav recognises
///   it by the marker file `.emonav-output`, which it writes first (state `running`) and completes at the
///   end of the run with the list of every file it wrote (state `complete`). A completed folder that also
///   holds a file the list does not name (a user's file) is refused; an interrupted run's folder (state
///   `running`) is emonav's alone and is replaced whole.
/// - Any other non-empty folder, and a path that is not a folder, is refused.
///
/// Everything is checked, and the folder is emptied and probed for writing, before the command does any
/// work; an error is an emonav::Error naming the path and the reason.

#include <string>
#include <string_view>

namespace emonav::report {

/// The marker's file name inside an output folder.
inline constexpr std::string_view kOutputMarker = ".emonav-output";

/// An output folder prepared under the rule above. Not thread-safe; one per run.
class OutputFolder {
public:
    /// Applies the rule to `path` for the command `command` (e.g. "emonav sim", recorded in the marker):
    /// creates, checks, empties and probes the folder, then writes the marker (state running). Throws
    /// emonav::Error naming `path` when it is not a folder, holds files emonav did not write, cannot be
    /// created, emptied or written.
    OutputFolder(const std::string& path, std::string command);

    /// Checks `path` under the rule without changing anything (throws like the constructor, except for
    /// failures that only creating, emptying or writing shows). Commands call it before slow set-up
    /// (loading or training a model), then construct the folder when they start writing.
    static void check(const std::string& path, const std::string& command);

    /// The folder, as given.
    const std::string& path() const { return path_; }
    /// `relative` inside the folder (no check).
    std::string file(std::string_view relative) const;
    /// Completes the marker with every regular file now under the folder (state complete). Call once,
    /// after the last output is written. Throws emonav::Error when the marker cannot be written.
    void seal() const;

private:
    std::string path_;
    std::string command_;
};

/// Throws emonav::Error naming `what` and `path` unless a file can be written at `path` without touching
/// anything: its folder exists and is writable, and `path` is absent or a writable regular file. For
/// single-file outputs (`legs train --out`, `sim --record-scans`), checked before the work starts.
void require_writable_file(const std::string& path, std::string_view what);

}  // namespace emonav::report
