#include "emonav/proxemics/config.hpp"
#include "emonav/core/detail/regular_file.hpp"

#include <fstream>
#include <sstream>

#include "yaml_util.hpp"

namespace emonav::proxemics {
namespace yu = emonav::yaml_util;

namespace {

void read_radius_map(const YAML::Node& node, ProxemicsParams& p, std::string_view where) {
    yu::require_map(node, where, "radius");
    if (!node.IsMap()) return;
    for (const auto& kv : node) {
        const std::string key = kv.first.as<std::string>();
        const std::string field = yu::join("radius", key);
        const Emotion e = parse_emotion(key, std::string(where) + ": " + field);
        const double v = yu::as_double(kv.second, where, field);
        switch (e) {
            case Emotion::happy: p.happy_radius = v; break;
            case Emotion::neutral: p.neutral_radius = v; break;
            case Emotion::angry: p.angry_radius = v; break;
            case Emotion::unknown: throw field_error(where, field, v, "unknown emotion always uses the neutral radius");
        }
    }
}

void read_age_map(const YAML::Node& node, ProxemicsParams& p, std::string_view where) {
    yu::require_map(node, where, "age");
    if (!node.IsMap()) return;
    for (const auto& kv : node) {
        const std::string key = kv.first.as<std::string>();
        const std::string prefix = yu::join("age", key);
        const AgeGroup a = parse_age_group(key, std::string(where) + ": " + prefix);
        if (a == AgeGroup::adult)
            throw field_error(where, prefix, key, "adults have no age term; use the emotion radii");
        yu::require_map(kv.second, where, prefix);
        yu::reject_unknown_keys(kv.second, {"extra", "min_radius"}, where, prefix);
        double& extra = a == AgeGroup::child ? p.child_extra : p.elderly_extra;
        double& min_radius = a == AgeGroup::child ? p.child_min_radius : p.elderly_min_radius;
        yu::read_double(kv.second, "extra", extra, where, prefix);
        yu::read_double(kv.second, "min_radius", min_radius, where, prefix);
    }
}

ConfusionMatrix read_matrix(const YAML::Node& node, std::string_view where) {
    yu::require_map(node, where, "matrix");
    ConfusionMatrix m;
    bool seen[3] = {false, false, false};
    for (const auto& kv : node) {
        const std::string key = kv.first.as<std::string>();
        const std::string field = yu::join("matrix", key);
        const Emotion e = parse_emotion(key, std::string(where) + ": " + field);
        if (e == Emotion::unknown) throw field_error(where, field, key, "rows are happy, neutral and angry");
        if (!kv.second.IsSequence() || kv.second.size() != 3)
            throw field_error(where, field, std::string("<row>"), "expected a list of 3 probabilities");
        const auto t = static_cast<std::size_t>(e);
        for (std::size_t r = 0; r < 3; ++r)
            m.p[t][r] = yu::as_double(kv.second[r], where, field + "[" + std::to_string(r) + "]");
        seen[t] = true;
    }
    for (std::size_t t = 0; t < 3; ++t)
        if (!seen[t])
            throw field_error(where, "matrix", std::string(to_string(static_cast<Emotion>(t))), "row is missing");
    try {
        m.validate();
    } catch (const Error& e) {
        throw Error(std::string(where) + ": " + e.what());
    }
    return m;
}

}  // namespace

ProxemicsParams proxemics_params_from_yaml(std::string_view yaml_text, std::string_view where) {
    const YAML::Node root = yu::parse(yaml_text, where);
    yu::require_map(root, where, "");
    yu::reject_unknown_keys(root, {"radius", "age", "confidence_threshold", "robot_radius", "body_radius"}, where, "");
    ProxemicsParams p;  // a temporary: the caller only ever sees a fully parsed, validated result
    if (root.IsMap()) {
        if (const YAML::Node n = root["radius"]) read_radius_map(n, p, where);
        if (const YAML::Node n = root["age"]) read_age_map(n, p, where);
        yu::read_double(root, "confidence_threshold", p.confidence_threshold, where, "");
        yu::read_double(root, "robot_radius", p.robot_radius, where, "");
        yu::read_double(root, "body_radius", p.body_radius, where, "");
    }
    try {
        p.validate();
    } catch (const Error& e) {
        throw Error(std::string(where) + ": " + e.what());
    }
    return p;
}

ProxemicsParams load_proxemics_params(const std::string& path) {
    core::detail::require_regular_file_or_absent(path, path, "file");
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot open proxemics parameter file");
    std::ostringstream text;
    text << in.rdbuf();
    return proxemics_params_from_yaml(text.str(), path);
}

std::unique_ptr<EmotionSource> emotion_source_from_yaml(std::string_view yaml_text, EmotionLookup truth,
                                                        std::string_view where) {
    const YAML::Node root = yu::parse(yaml_text, where);
    yu::require_map(root, where, "");
    if (!root.IsMap() || !root["type"]) throw field_error(where, "type", std::string("<missing>"), "is required");
    const std::string type = yu::as_text(root["type"], where, "type");
    if (type == "unknown") {
        yu::reject_unknown_keys(root, {"type"}, where, "");
        return std::make_unique<UnknownEmotionSource>();
    }
    if (!truth) throw Error(std::string(where) + ": type '" + type + "' needs a ground-truth lookup");
    if (type == "known") {
        yu::reject_unknown_keys(root, {"type"}, where, "");
        return std::make_unique<KnownEmotionSource>(std::move(truth));
    }
    if (type != "noisy") throw field_error(where, "type", type, "expected known, unknown or noisy");
    yu::reject_unknown_keys(root, {"type", "accuracy", "matrix", "seed", "mode"}, where, "");
    if (root["accuracy"] && root["matrix"])
        throw field_error(where, "matrix", std::string("<given>"), "give either accuracy or matrix, not both");
    ConfusionMatrix m = ConfusionMatrix::with_accuracy(1.0);
    if (const YAML::Node n = root["accuracy"]) {
        const double acc = yu::as_double(n, where, "accuracy");
        require(std::isfinite(acc) && acc >= 0.0 && acc <= 1.0, where, "accuracy", acc, "must lie in [0, 1]");
        m = ConfusionMatrix::with_accuracy(acc);
    } else if (const YAML::Node n = root["matrix"]) {
        m = read_matrix(n, where);
    } else {
        throw field_error(where, "accuracy", std::string("<missing>"), "a noisy source needs accuracy or matrix");
    }
    const std::uint32_t seed = root["seed"] ? yu::as_u32(root["seed"], where, "seed") : 1u;
    NoiseMode mode = NoiseMode::per_tick;
    if (const YAML::Node n = root["mode"])
        mode = parse_noise_mode(yu::as_text(n, where, "mode"), std::string(where) + ": mode");
    return std::make_unique<NoisyEmotionSource>(std::move(truth), m, seed, mode);
}

}  // namespace emonav::proxemics
