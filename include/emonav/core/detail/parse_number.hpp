#pragma once
/// \file
/// Internal: strict parsing of one number token for the text loaders (scans CSV, forest files, trajectory
/// logs), telling a malformed token apart from one that is a number but does not fit the type, so that
/// an error says "1e300 is outside the range of a 32-bit float" rather than "not a number".

#include <charconv>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "emonav/core/error.hpp"

namespace emonav::core::detail {

/// The outcome of parse_number().
enum class NumberParse : std::uint8_t {
    ok,            ///< the whole token is a number of the type
    empty,         ///< nothing but blanks
    malformed,     ///< not a number (or trailing characters)
    out_of_range,  ///< a number, but beyond what the type holds (or below the smallest float magnitude)
};

/// Parses `text` (surrounding spaces, tabs and a carriage return are ignored; a leading '+' is accepted)
/// into `value` with std::from_chars: the C locale, decimal or scientific notation, and for floating-point
/// types also "inf" and "nan". `value` is written only on NumberParse::ok. Thread-safe.
template <typename T>
NumberParse parse_number(std::string_view text, T& value) {
    static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, "parse_number needs a number type");
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) text.remove_suffix(1);
    if (text.empty()) return NumberParse::empty;
    const char* first = text.data();
    const char* last = text.data() + text.size();
    if (*first == '+' && last - first > 1 && first[1] != '-') ++first;
    T parsed{};
    const std::from_chars_result r = std::from_chars(first, last, parsed);
    if (r.ec == std::errc::result_out_of_range && r.ptr == last) return NumberParse::out_of_range;
    if (r.ec != std::errc() || r.ptr != last) return NumberParse::malformed;
    value = parsed;
    return NumberParse::ok;
}

/// The reason to put in an error message for a failed parse of type T, e.g. "not a number",
/// "outside the range of a 32-bit float (magnitudes about 1.2e-38 to 3.4e38, or 0)",
/// "outside the integer range [-2147483648, 2147483647]".
template <typename T>
std::string number_parse_reason(NumberParse result) {
    switch (result) {
        case NumberParse::ok: return "ok";
        case NumberParse::empty: return "empty, expected a number";
        case NumberParse::malformed: return std::is_integral_v<T> ? "not an integer" : "not a number";
        case NumberParse::out_of_range: break;
    }
    if constexpr (std::is_same_v<T, float>) {
        return "outside the range of a 32-bit float (magnitudes about 1.2e-38 to 3.4e38, or 0)";
    } else if constexpr (std::is_floating_point_v<T>) {
        return "outside the range of a 64-bit double (magnitudes about 2.2e-308 to 1.8e308, or 0)";
    } else {
        return "outside the integer range [" + std::to_string(std::numeric_limits<T>::min()) + ", " +
               std::to_string(std::numeric_limits<T>::max()) + "]";
    }
}

/// Parses `text` into a T or throws field_error(where, field, text, number_parse_reason<T>(...)).
template <typename T>
T parse_number_or_throw(std::string_view text, std::string_view where, std::string_view field) {
    T value{};
    const NumberParse r = parse_number(text, value);
    if (r != NumberParse::ok) throw field_error(where, field, text, number_parse_reason<T>(r));
    return value;
}

}  // namespace emonav::core::detail
