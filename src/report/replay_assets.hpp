#pragma once
// The replay page's assets (src/report/replay/: the HTML skeleton, its style and script), embedded into
// the library at configure time (cmake/EmonavEmbedAssets.cmake writes their definitions).
#include <string_view>

namespace emonav::report::detail {

extern const std::string_view kReplayPage;  ///< page.html: the skeleton with {{TITLE}}, {{STYLE}}, {{DATA}}, {{SCRIPT}}
extern const std::string_view kReplayStyle;   ///< replay.css
extern const std::string_view kReplayScript;  ///< replay.js

}  // namespace emonav::report::detail
