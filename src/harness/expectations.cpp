// The `expect:` block of a scenario: strict parsing and evaluation against a run's result.
#include "emonav_harness/expectations.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "emonav/core/detail/parse_number.hpp"
#include "emonav/core/detail/regular_file.hpp"
#include "emonav/core/error.hpp"
#include "yaml_reader.hpp"

namespace emonav::sim {

namespace {

enum class Kind { boolean, count, fraction, distance, signed_distance, duration, scenario_name };

struct KeySpec {
    const char* key;
    Kind kind;
};

// One row per key (expectations.hpp documents each).
constexpr KeySpec kKeys[] = {
    {"max_collisions", Kind::count},
    {"max_person_collisions", Kind::count},
    {"max_robot_caused_contacts", Kind::count},
    {"max_sii_above", Kind::fraction},
    {"max_sii_below", Kind::fraction},
    {"max_time_to_goal_s", Kind::duration},
    {"min_center_distance_above", Kind::distance},
    {"min_surface_distance_above", Kind::signed_distance},
    {"reached_goal", Kind::boolean},
    {"shorter_than", Kind::scenario_name},
};

const KeySpec* find_key(const std::string& key) {
    for (const KeySpec& k : kKeys)
        if (key == k.key) return &k;
    return nullptr;
}

std::string allowed_list() {
    std::string list;
    for (const KeySpec& k : kKeys) list += (list.empty() ? "" : ", ") + std::string(k.key);
    return list;
}

double number_value(const std::string& text) {
    double v = 0.0;
    core::detail::parse_number(text, v);
    return v;
}

// Checks `value` for `spec`; throws naming source and expect.<key>.
void validate_value(const KeySpec& spec, const std::string& value, const std::string& source) {
    const std::string field = std::string("expect.") + spec.key;
    auto number = [&](double lo, double hi, const char* range) {
        double v = 0.0;
        const auto r = core::detail::parse_number(value, v);
        if (r != core::detail::NumberParse::ok)
            throw field_error(source, field, value, core::detail::number_parse_reason<double>(r));
        if (!std::isfinite(v) || v < lo || v > hi)
            throw field_error(source, field, value, std::string("must be in ") + range);
    };
    switch (spec.kind) {
        case Kind::boolean:
            if (value != "true" && value != "false") throw field_error(source, field, value, "must be true or false");
            return;
        case Kind::count: {
            long long n = 0;
            if (core::detail::parse_number(value, n) != core::detail::NumberParse::ok || n < 0)
                throw field_error(source, field, value, "must be an integer >= 0");
            return;
        }
        case Kind::fraction: number(0.0, 1.0, "[0, 1]"); return;
        case Kind::distance: number(0.0, 1e6, "[0, 1e6] m"); return;
        case Kind::signed_distance: number(-1e6, 1e6, "[-1e6, 1e6] m"); return;
        case Kind::duration: number(1e-9, 1e9, "(0, 1e9] s"); return;
        case Kind::scenario_name:
            if (value.empty()) throw field_error(source, field, value, "must name a scenario");
            for (char c : value)
                if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
                    throw field_error(source, field, value, "must be a scenario name ([A-Za-z0-9_-]+)");
            return;
    }
}

std::string text(double v) {
    if (std::isnan(v)) return "n/a";
    if (std::isinf(v)) return v > 0 ? "none (no people)" : "-inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", v);
    return buf;
}

}  // namespace

int ExpectationReport::failures() const {
    int n = 0;
    for (const auto& o : outcomes) n += o.verdict == ExpectationVerdict::failed ? 1 : 0;
    return n;
}

std::string ExpectationReport::describe(ExpectationVerdict which) const {
    std::string out;
    for (const auto& o : outcomes) {
        if (o.verdict != which) continue;
        if (!out.empty()) out += "; ";
        out += o.key + " " + o.expected + ": got " + o.actual;
        if (!o.note.empty()) out += " (" + o.note + ")";
    }
    return out;
}

const std::vector<std::string>& ScenarioExpectations::keys() {
    static const std::vector<std::string> list = [] {
        std::vector<std::string> v;
        for (const KeySpec& k : kKeys) v.emplace_back(k.key);
        return v;
    }();
    return list;
}

ScenarioExpectations ScenarioExpectations::parse(const std::map<std::string, std::string>& entries,
                                                 const std::string& source) {
    for (const auto& [key, value] : entries) {
        const KeySpec* spec = find_key(key);
        if (!spec) {
            std::string reason = "unknown key (allowed: " + allowed_list() + ")";
            if (key == "min_distance_above") reason = "renamed to min_center_distance_above; " + reason;
            throw field_error(source, "expect." + key, key, reason);
        }
        validate_value(*spec, value, source);
    }
    ScenarioExpectations e;
    e.entries_ = entries;
    return e;
}

std::vector<std::string> ScenarioExpectations::references() const {
    std::vector<std::string> out;
    if (auto it = entries_.find("shorter_than"); it != entries_.end()) out.push_back(it->second);
    return out;
}

ExpectationReport ScenarioExpectations::check(const RunResult& r,
                                              const std::function<const RunResult*(const std::string&)>& other) const {
    ExpectationReport report;
    report.scenario = r.name;
    const metrics::EpisodeMetrics& m = r.metrics;
    for (const auto& [key, value] : entries_) {
        ExpectationOutcome o;
        o.key = key;
        o.expected = value;
        bool ok = true;
        if (key == "reached_goal") {
            o.actual = r.reached_goal ? "true" : "false";
            ok = o.actual == value;
        } else if (key == "max_collisions") {
            o.actual = std::to_string(r.world_collisions);
            ok = r.world_collisions <= std::stoll(value);
        } else if (key == "max_person_collisions") {
            o.actual = std::to_string(m.collisions);
            ok = m.collisions <= std::stoll(value);
        } else if (key == "max_robot_caused_contacts") {
            o.actual = std::to_string(r.contacts.robot_caused);
            ok = r.contacts.robot_caused <= std::stoll(value);
        } else if (key == "max_sii_below") {
            o.actual = text(m.max_sii_true);
            ok = m.max_sii_true < number_value(value);
        } else if (key == "max_sii_above") {
            o.actual = text(m.max_sii_true);
            ok = m.max_sii_true > number_value(value);
        } else if (key == "min_center_distance_above") {
            o.actual = text(m.min_center_distance_m);
            ok = m.min_center_distance_m > number_value(value);  // inf (no people) passes
        } else if (key == "min_surface_distance_above") {
            o.actual = text(m.min_surface_distance_m);
            ok = m.min_surface_distance_m > number_value(value);
        } else if (key == "max_time_to_goal_s") {
            o.actual = r.reached_goal ? text(m.time_to_goal_s) : "goal not reached";
            ok = r.reached_goal && m.time_to_goal_s <= number_value(value);
        } else if (key == "shorter_than") {
            const RunResult* ref = other ? other(value) : nullptr;
            o.actual = text(m.path_length_m) + " m";
            if (!ref) {
                o.verdict = ExpectationVerdict::skipped;
                o.note = "scenario '" + value + "' is not in this run";
                report.outcomes.push_back(o);
                continue;
            }
            o.note = value + ": " + text(ref->metrics.path_length_m) + " m";
            ok = m.path_length_m < ref->metrics.path_length_m;
        }
        o.verdict = ok ? ExpectationVerdict::passed : ExpectationVerdict::failed;
        report.outcomes.push_back(o);
    }
    return report;
}

ScenarioExpectations parse_expectations(std::string_view yaml_text, const std::string& source) {
    YAML::Node root;
    try {
        root = YAML::Load(std::string(yaml_text));
    } catch (const YAML::Exception& e) {
        throw Error(source + ": malformed YAML: " + e.what());
    }
    const detail::YamlReader reader(source);
    if (!root.IsMap()) reader.fail("<root>", detail::YamlReader::text(root), "must be a mapping");
    const YAML::Node block = root["expect"];
    if (!block) return {};
    // The same shape rule as the scenario loader's, then the strict keys and values.
    if (!block.IsMap()) reader.fail("expect", detail::YamlReader::text(block), "must be a mapping of name: value");
    std::map<std::string, std::string> entries;
    for (const auto& kv : block) {
        if (!kv.first.IsScalar()) reader.fail("expect", detail::YamlReader::text(kv.first), "keys must be plain names");
        const std::string key = kv.first.Scalar();
        if (!kv.second.IsScalar())
            reader.fail("expect." + key, detail::YamlReader::text(kv.second), "must be a scalar");
        entries[key] = kv.second.Scalar();
    }
    return ScenarioExpectations::parse(entries, source);
}

ScenarioExpectations load_expectations(const std::string& path) {
    core::detail::require_regular_file_or_absent(path, path, "file");
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot open scenario file");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_expectations(text.str(), path);
}

}  // namespace emonav::sim
