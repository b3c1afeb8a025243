#pragma once
// Internal helpers for reading emonav parameters with yaml-cpp (never exposed in public headers).

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include "emonav/core/error.hpp"

namespace emonav::yaml_util {

/// Parses `text` into a node; malformed YAML -> emonav::Error naming `where` and yaml-cpp's message.
inline YAML::Node parse(std::string_view text, std::string_view where) {
    try {
        return YAML::Load(std::string(text));
    } catch (const YAML::Exception& e) {
        throw Error(std::string(where) + ": malformed YAML: " + e.what());
    }
}

/// "a.b" from a prefix and a key ("" prefix gives the key alone).
inline std::string join(std::string_view prefix, std::string_view key) {
    return prefix.empty() ? std::string(key) : std::string(prefix) + "." + std::string(key);
}

/// Requires `node` to be a mapping (or null, meaning empty) named `key` in `where`.
inline void require_map(const YAML::Node& node, std::string_view where, std::string_view key) {
    if (!node.IsMap() && !node.IsNull())
        throw Error(std::string(where) + ": " + (key.empty() ? std::string("document") : std::string(key)) +
                    ": expected a mapping");
}

/// Throws naming the first key of mapping `node` that is not in `allowed`.
inline void reject_unknown_keys(const YAML::Node& node, std::initializer_list<std::string_view> allowed,
                                std::string_view where, std::string_view prefix) {
    if (!node.IsMap()) return;
    for (const auto& kv : node) {
        const std::string key = kv.first.as<std::string>();
        bool ok = false;
        for (std::string_view a : allowed) ok = ok || key == a;
        if (!ok) {
            std::string expected;
            for (std::string_view a : allowed) expected.append(expected.empty() ? "" : ", ").append(a);
            throw field_error(where, join(prefix, key), key, "unknown key; expected one of " + expected);
        }
    }
}

/// The scalar `node` as a double; anything else -> emonav::Error naming the key.
inline double as_double(const YAML::Node& node, std::string_view where, std::string_view key) {
    if (node.IsScalar()) {
        try {
            return node.as<double>();
        } catch (const YAML::Exception&) {
        }
    }
    throw field_error(where, key, node.IsScalar() ? node.Scalar() : std::string("<not a scalar>"), "expected a number");
}

/// The scalar `node` as text; anything else -> emonav::Error naming the key.
inline std::string as_text(const YAML::Node& node, std::string_view where, std::string_view key) {
    if (node.IsScalar()) return node.Scalar();
    throw field_error(where, key, std::string("<not a scalar>"), "expected text");
}

/// The scalar `node` as a 32-bit unsigned integer; anything else -> emonav::Error naming the key.
inline std::uint32_t as_u32(const YAML::Node& node, std::string_view where, std::string_view key) {
    if (node.IsScalar()) {
        try {
            const long long v = node.as<long long>();
            if (v >= 0 && v <= 0xFFFFFFFFLL) return static_cast<std::uint32_t>(v);
        } catch (const YAML::Exception&) {
        }
    }
    throw field_error(where, key, node.IsScalar() ? node.Scalar() : std::string("<not a scalar>"),
                      "expected an integer in [0, 2^32)");
}

/// Sets `out` from `map[key]` when present.
inline void read_double(const YAML::Node& map, const char* key, double& out, std::string_view where,
                        std::string_view prefix) {
    if (const YAML::Node n = map[key]) out = as_double(n, where, join(prefix, key));
}

}  // namespace emonav::yaml_util
