#pragma once
// Checks on generated HTML pages: that a page needs nothing outside itself.
#include <string>
#include <vector>

namespace emonav::test {

/// Every place where `html` refers to or could fetch something outside itself: tags that load a resource
/// (link, img, iframe, object, embed, audio, video, source), src= attributes, href= not to "#...", CSS
/// url() not to "#...", @import, absolute http(s) or scheme-relative URLs (the SVG namespace name excepted),
/// and the script network APIs (fetch, XMLHttpRequest, WebSocket, EventSource, sendBeacon, import()).
/// Each entry is the offending text with some context; empty when the page is self-contained.
inline std::vector<std::string> external_references(const std::string& html) {
    std::vector<std::string> found;
    auto lower = html;
    for (char& c : lower) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    auto report = [&](std::size_t at) { found.push_back(html.substr(at, 60)); };
    auto each = [&](const std::string& needle, auto&& accept) {
        for (std::size_t at = lower.find(needle); at != std::string::npos; at = lower.find(needle, at + 1))
            if (!accept(at + needle.size())) report(at);
    };
    const auto never = [](std::size_t) { return false; };
    for (const char* tag : {"<link", "<img", "<iframe", "<object", "<embed", "<audio", "<video", "<source"})
        each(tag, never);
    for (const char* api : {"fetch(", "xmlhttprequest", "websocket", "eventsource", "sendbeacon", "import(", "@import"})
        each(api, never);
    each("src=", never);
    each("href=", [&](std::size_t v) { return v + 1 < lower.size() && lower[v + 1] == '#'; });
    each("url(", [&](std::size_t v) {
        std::size_t i = v;
        while (i < lower.size() && (lower[i] == '\'' || lower[i] == '"' || lower[i] == ' ')) ++i;
        return i < lower.size() && lower[i] == '#';
    });
    const std::string svg_namespace = "http://www.w3.org/2000/svg";
    each("http://", [&](std::size_t v) { return lower.compare(v - 7, svg_namespace.size(), svg_namespace) == 0; });
    each("https://", never);
    each("\"//", never);
    each("'//", never);
    return found;
}

}  // namespace emonav::test
