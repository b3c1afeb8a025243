#pragma once
/// \file
/// emonav::Error, the one exception type of the library, and helpers that build messages naming the
/// file, field and value at fault.

#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace emonav {

/// Thrown on misuse and malformed input: invalid parameters, NaN poses, unreadable or malformed files.
/// Expected outcomes (no path, off the map, ...) are status values, never this exception.
/// The message always names what was wrong: the file and/or field, and the offending value.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// `text` made safe to print in a message: printable ASCII is kept, every other byte (control characters,
/// bytes of binary files, invalid or non-ASCII UTF-8) becomes \xNN, and text longer than `max_bytes` is cut
/// there with "... (N bytes)" appended. A file's garbage bytes therefore never reach a terminal raw.
inline std::string printable(std::string_view text, std::size_t max_bytes = 200) {
    static constexpr char hex[] = "0123456789abcdef";
    std::string out;
    const std::size_t shown = text.size() < max_bytes ? text.size() : max_bytes;
    out.reserve(shown + 16);
    for (std::size_t i = 0; i < shown; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7f && c != '\\') {
            out.push_back(static_cast<char>(c));
        } else if (c == '\\') {
            out.append("\\\\");
        } else {
            out.append("\\x").push_back(hex[c >> 4]);
            out.push_back(hex[c & 0xf]);
        }
    }
    if (shown < text.size()) out.append("... (").append(std::to_string(text.size())).append(" bytes)");
    return out;
}

namespace detail {
template <typename T>
std::string to_text(const T& value) {
    std::ostringstream os;
    os.precision(17);
    os << value;
    return os.str();
}
inline std::string to_text(std::string_view value) { return "'" + printable(value) + "'"; }
inline std::string to_text(const std::string& value) { return to_text(std::string_view(value)); }
inline std::string to_text(const char* value) { return to_text(std::string_view(value)); }
}  // namespace detail

/// Builds "<where>: <field> = <value>: <reason>", e.g. "office.yaml: resolution = -0.05: must be > 0".
/// A text value is quoted and passed through printable() (escaped bytes, at most 200 shown).
/// \param where a file path or a struct name (e.g. "DwaParams"); may be empty.
template <typename T>
Error field_error(std::string_view where, std::string_view field, const T& value, std::string_view reason) {
    std::string message;
    if (!where.empty()) message.append(where).append(": ");
    message.append(field).append(" = ").append(detail::to_text(value)).append(": ").append(reason);
    return Error(message);
}

/// Throws field_error(where, field, value, reason) unless `condition` holds.
template <typename T>
void require(bool condition, std::string_view where, std::string_view field, const T& value, std::string_view reason) {
    if (!condition) throw field_error(where, field, value, reason);
}

}  // namespace emonav
