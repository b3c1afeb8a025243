#pragma once
/// \file
/// An index page of episodes: one HTML file with a table, one row per episode (its summary cells) and
/// links to the episode's own files (its replay, figures, metrics) by relative path. Works offline.

#include <string>
#include <utility>
#include <vector>

namespace emonav::report {

/// One episode's row.
struct IndexRow {
    std::vector<std::string> cells;  ///< formatted text, one per header column (escaped when written)
    /// (label, relative path) pairs, e.g. ("replay", "angry_known/replay.html"), shown in a last column.
    std::vector<std::pair<std::string, std::string>> links;
};

/// The index page: `title`, an optional paragraph `intro`, and a table of `header` columns plus a links
/// column. Throws emonav::Error naming the row and value when a row's cell count differs from the header's
/// or a link is not a relative path inside the folder (a scheme such as "http:", a leading '/', or a ".."
/// part), so the page never points outside its own folder. Deterministic.
std::string episode_index_html(const std::string& title, const std::string& intro,
                               const std::vector<std::string>& header, const std::vector<IndexRow>& rows);

}  // namespace emonav::report
