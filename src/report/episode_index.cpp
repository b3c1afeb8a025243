// The index page of episodes: a table of summary rows with relative links to each episode's files.
#include "emonav/report/episode_index.hpp"

#include <algorithm>
#include <string>
#include <string_view>

#include "emonav/core/error.hpp"
#include "emonav/report/svg.hpp"

namespace emonav::report {

namespace {

constexpr const char* kWhere = "episode_index_html";

bool relative_inside(std::string_view href) {
    if (href.empty() || href.front() == '/' || href.front() == '\\') return false;
    if (href.find(':') != std::string_view::npos) return false;  // any scheme, or a Windows drive
    std::size_t start = 0;
    while (start <= href.size()) {
        const std::size_t end = std::min(href.find_first_of("/\\", start), href.size());
        if (href.substr(start, end - start) == "..") return false;
        start = end + 1;
    }
    return true;
}

/// `href` with every byte outside the unreserved set (RFC 3986) and '/' percent-encoded.
std::string url_path(std::string_view href) {
    static const char* const hex = "0123456789ABCDEF";
    std::string out;
    for (const char ch : href) {
        const auto c = static_cast<unsigned char>(ch);
        const bool alnum = (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
        if (alnum || c == '-' || c == '_' || c == '.' || c == '~' || c == '/') {
            out += ch;
        } else {
            out += '%';
            out += hex[c >> 4];
            out += hex[c & 15];
        }
    }
    return out;
}

constexpr const char* kStyle =
    "body{font-family:\"DejaVu Sans\",Arial,sans-serif;font-size:14px;margin:1rem;color:#1a1a1a}"
    "h1{font-size:1.3rem}table{border-collapse:collapse}"
    "th,td{padding:0.2rem 0.5rem;border-bottom:1px solid #dddddd;text-align:left;white-space:nowrap}"
    "td.links a{margin-right:0.6rem}";

}  // namespace

std::string episode_index_html(const std::string& title, const std::string& intro,
                               const std::vector<std::string>& header, const std::vector<IndexRow>& rows) {
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const std::string row = "rows[" + std::to_string(r) + "]";
        require(rows[r].cells.size() == header.size(), kWhere, row + ".cells.size()", rows[r].cells.size(),
                "must equal the header's " + std::to_string(header.size()) + " columns");
        for (const auto& [label, href] : rows[r].links)
            require(relative_inside(href), kWhere, row + ".links[" + label + "]", href,
                    "must be a relative path inside the folder (no scheme, no leading '/', no '..')");
    }
    std::string out;
    out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    out += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'\">\n";
    out += "<title>" + xml_escape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
    out += "<h1>" + xml_escape(title) + "</h1>\n";
    if (!intro.empty()) out += "<p>" + xml_escape(intro) + "</p>\n";
    out += "<table>\n<thead><tr>";
    for (const std::string& h : header) out += "<th>" + xml_escape(h) + "</th>";
    out += "<th>files</th></tr></thead>\n<tbody>\n";
    for (const IndexRow& row : rows) {
        out += "<tr>";
        for (const std::string& c : row.cells) out += "<td>" + xml_escape(c) + "</td>";
        out += "<td class=\"links\">";
        for (const auto& [label, href] : row.links)
            out += "<a href=\"" + url_path(href) + "\">" + xml_escape(label) + "</a>";
        out += "</td></tr>\n";
    }
    out += "</tbody>\n</table>\n</body>\n</html>\n";
    return out;
}

}  // namespace emonav::report
