#pragma once
/// \file
/// Internal: the check every file loader makes before opening its input, so that a path naming a device,
/// a FIFO or a folder (e.g. "/dev/zero" in a map YAML's `image:` key) is an error instead of an endless
/// read or a blocked open.

#include <filesystem>
#include <string>
#include <system_error>

#include "emonav/core/error.hpp"

namespace emonav::core::detail {

/// Throws emonav::Error naming `source` and `field` when `path` exists but is not a regular file (or a
/// symbolic link to one). A path that does not exist passes: opening it then reports "cannot open".
/// Thread-safe (no state).
inline void require_regular_file_or_absent(const std::string& path, const std::string& source,
                                           const std::string& field) {
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) return;
    if (!std::filesystem::is_regular_file(status))
        throw field_error(source, field, path, "not a regular file (a folder, device or pipe)");
}

}  // namespace emonav::core::detail
