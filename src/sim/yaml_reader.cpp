// Strict YAML reading shared by the scenario and study loaders.
#include "yaml_reader.hpp"

#include <cmath>
#include <sstream>

#include "emonav/core/error.hpp"

namespace emonav::sim::detail {

void YamlReader::fail(const std::string& key, const std::string& value, const std::string& reason) const {
    throw field_error(src_, key, value, reason);
}

void YamlReader::keys(const YAML::Node& n, const std::string& where, const std::set<std::string>& allowed) const {
    if (!n.IsMap()) fail(where.empty() ? "<root>" : where, text(n), "must be a mapping");
    std::set<std::string> seen;
    for (const auto& kv : n) {
        if (!kv.first.IsScalar()) fail(where.empty() ? "<root>" : where, text(kv.first), "keys must be plain names");
        const std::string k = kv.first.Scalar();
        if (!seen.insert(k).second) fail(join(where, k), k, "duplicate key");
        if (!allowed.count(k)) {
            std::string list;
            for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
            fail(join(where, k), k, "unknown key (allowed: " + list + ")");
        }
    }
}

std::string YamlReader::text(const YAML::Node& n) {
    if (n.IsScalar()) return n.Scalar();
    std::ostringstream os;
    os << n;
    return os.str();
}

double YamlReader::number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(key, text(n), "must be a number");
    try {
        const double v = n.as<double>();
        if (!std::isfinite(v)) fail(key, text(n), "must be finite");
        return v;
    } catch (const YAML::Exception&) {
        fail(key, text(n), "must be a number");
    }
}

double YamlReader::number_in(const YAML::Node& n, const std::string& key, double lo, double hi,
                             const char* range) const {
    const double v = number(n, key);
    if (v < lo || v > hi) fail(key, text(n), std::string("must be in ") + range);
    return v;
}

bool YamlReader::boolean(const YAML::Node& n, const std::string& key) const {
    try {
        if (n.IsScalar()) return n.as<bool>();
    } catch (const YAML::Exception&) {
    }
    fail(key, text(n), "must be true or false");
}

std::string YamlReader::string(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(key, text(n), "must be a string");
    return n.Scalar();
}

std::vector<double> YamlReader::numbers(const YAML::Node& n, const std::string& key, std::size_t lo,
                                        std::size_t hi) const {
    if (!n.IsSequence() || n.size() < lo || n.size() > hi)
        fail(key, text(n),
             "must be a list of " + std::to_string(lo) + (lo == hi ? "" : "-" + std::to_string(hi)) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < n.size(); ++i) out.push_back(number(n[i], key + "[" + std::to_string(i) + "]"));
    return out;
}

}  // namespace emonav::sim::detail
