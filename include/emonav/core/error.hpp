#pragma once
/// \file
/// emonav::Error, the one exception type of the library, and helpers that build messages naming the
/// file, field and value at fault.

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

namespace detail {
template <typename T>
std::string to_text(const T& value) {
    std::ostringstream os;
    os.precision(17);
    os << value;
    return os.str();
}
inline std::string to_text(const std::string& value) { return "'" + value + "'"; }
inline std::string to_text(std::string_view value) { return "'" + std::string(value) + "'"; }
inline std::string to_text(const char* value) { return "'" + std::string(value) + "'"; }
}  // namespace detail

/// Builds "<where>: <field> = <value>: <reason>", e.g. "office.yaml: resolution = -0.05: must be > 0".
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
void require(bool condition, std::string_view where, std::string_view field, const T& value,
             std::string_view reason) {
    if (!condition) throw field_error(where, field, value, reason);
}

}  // namespace emonav
