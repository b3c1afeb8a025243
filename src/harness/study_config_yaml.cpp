// Reading a study configuration from YAML, with strict key and value checks.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "emonav/core/detail/regular_file.hpp"
#include "emonav_harness/study_config.hpp"
#include "yaml_reader.hpp"

namespace emonav::sim {

namespace {

// Reads YAML into a StudyConfig, naming "<file>: <key path>" in every error.
class StudyReader : public detail::YamlReader {
public:
    explicit StudyReader(std::string source) : YamlReader(std::move(source)) {}

    long integer(const YAML::Node& n, const std::string& key, long lo, long hi) const {
        const double v = number(n, key);
        if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
            fail(key, text(n), "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
        return static_cast<long>(v);
    }
    std::uint64_t seed(const YAML::Node& n, const std::string& key) const {
        if (!n.IsScalar()) fail(key, text(n), "must be a non-negative integer");
        try {
            return n.as<std::uint64_t>();
        } catch (const YAML::Exception&) {
            fail(key, text(n), "must be a non-negative integer");
        }
    }
    // [lo, hi] or a single number (lo = hi).
    StudyRange range(const YAML::Node& n, const std::string& key) const {
        if (n.IsScalar()) {
            const double v = number(n, key);
            return {v, v};
        }
        if (!n.IsSequence() || n.size() != 2) fail(key, text(n), "must be a number or [lo, hi]");
        const StudyRange r{number(n[0], key + "[0]"), number(n[1], key + "[1]")};
        if (r.lo > r.hi) fail(key, text(n), "must satisfy lo <= hi");
        return r;
    }

    void family(const YAML::Node& n, const std::string& key, StudyFamilyParams& f) const {
        // Each family accepts the ranges it reads (docs/study.md).
        std::set<std::string> allowed{"weight", "length", "width"};
        switch (f.family) {
            case StudyFamily::passing_standing: allowed.insert({"person_distance", "lateral_offset"}); break;
            case StudyFamily::corridor_oncoming: allowed.insert({"lateral_offset"}); break;
            case StudyFamily::crossing: allowed.insert({"person_distance", "timing_jitter"}); break;
            case StudyFamily::group:
                allowed.insert({"person_distance", "lateral_offset", "group_size", "group_radius"});
                break;
            case StudyFamily::cluttered_room: allowed.insert({"person_distance", "lateral_offset", "furniture"}); break;
        }
        if (n.IsNull()) return;  // "crossing:" alone = defaults
        keys(n, key, allowed);
        if (n["weight"]) f.weight = number(n["weight"], key + ".weight");
        auto rng = [&](const char* name, StudyRange& r) {
            if (n[name]) r = range(n[name], key + "." + name);
        };
        rng("length", f.length);
        rng("width", f.width);
        rng("person_distance", f.person_distance);
        rng("lateral_offset", f.lateral_offset);
        rng("group_size", f.group_size);
        rng("group_radius", f.group_radius);
        rng("furniture", f.furniture);
        rng("timing_jitter", f.timing_jitter);
    }

    StudyConfig read(const YAML::Node& root) const {
        StudyConfig c;
        c.source = source();
        if (root.IsNull())
            fail("<root>", "",
                 "the file is empty (or only comments): a study config states `version: " +
                     std::to_string(kStudyConfigVersion) + "` and the keys it changes");
        keys(root, "",
             {"version", "episodes", "seed", "duration", "map_resolution", "laser", "people_source", "local_planner",
              "leg_model", "bootstrap_resamples", "accuracies", "emotions", "ages", "walker_speed", "laser_noise",
              "families"});
        if (!root["version"])
            fail("version", "missing",
                 "a study config starts with `version: " + std::to_string(kStudyConfigVersion) +
                     "` (so that a file cut off or of another kind cannot pass as valid)");
        if (integer(root["version"], "version", 0, 1000000) != kStudyConfigVersion)
            fail("version", text(root["version"]),
                 "unsupported (this emonav reads version " + std::to_string(kStudyConfigVersion) + ")");
        if (root["episodes"]) c.episodes = static_cast<int>(integer(root["episodes"], "episodes", 1, 10000000));
        if (root["seed"]) c.seed = seed(root["seed"], "seed");
        if (root["duration"]) c.duration = number(root["duration"], "duration");
        if (root["map_resolution"]) c.map_resolution = number(root["map_resolution"], "map_resolution");
        if (root["laser"]) c.laser = string(root["laser"], "laser");
        if (root["people_source"])
            c.people_source = parse_people_source(string(root["people_source"], "people_source"), source());
        if (root["local_planner"])
            c.local_planner = parse_local_planner(string(root["local_planner"], "local_planner"), source());
        if (root["leg_model"]) {
            std::filesystem::path p = string(root["leg_model"], "leg_model");
            if (p.is_relative() && !source().empty() && source().front() != '<')
                p = std::filesystem::path(source()).parent_path() / p;
            c.leg_model = p.string();
        }
        if (root["bootstrap_resamples"])
            c.bootstrap_resamples =
                static_cast<int>(integer(root["bootstrap_resamples"], "bootstrap_resamples", 100, 1000000));
        if (const YAML::Node a = root["accuracies"]) {
            if (!a.IsSequence() || a.size() == 0) fail("accuracies", text(a), "must be a non-empty list of numbers");
            c.accuracies.clear();
            for (std::size_t i = 0; i < a.size(); ++i) {
                const std::string k = "accuracies[" + std::to_string(i) + "]";
                const double v = number(a[i], k);
                if (!(v > 0.0 && v <= 1.0)) fail(k, text(a[i]), "must be in (0, 1]");
                c.accuracies.push_back(v);
            }
        }
        if (const YAML::Node e = root["emotions"]) {
            if (!e.IsSequence() || e.size() == 0) fail("emotions", text(e), "must be a non-empty list");
            c.emotions.clear();
            for (std::size_t i = 0; i < e.size(); ++i) {
                const std::string k = "emotions[" + std::to_string(i) + "]";
                const proxemics::Emotion em = proxemics::parse_emotion(string(e[i], k), source() + ": " + k);
                if (em == proxemics::Emotion::unknown) fail(k, text(e[i]), "must be happy, neutral or angry");
                c.emotions.push_back(em);
            }
        }
        if (const YAML::Node a = root["ages"]) {
            keys(a, "ages", {"child", "adult", "elderly"});
            c.age_weights = {0.0, 0.0, 0.0};
            const char* names[3] = {"child", "adult", "elderly"};
            for (int i = 0; i < 3; ++i)
                if (a[names[i]]) {
                    const double v = number(a[names[i]], std::string("ages.") + names[i]);
                    if (v < 0.0) fail(std::string("ages.") + names[i], text(a[names[i]]), "must be >= 0");
                    c.age_weights[static_cast<std::size_t>(i)] = v;
                }
        }
        if (root["walker_speed"]) c.walker_speed = range(root["walker_speed"], "walker_speed");
        if (root["laser_noise"]) c.laser_noise = range(root["laser_noise"], "laser_noise");
        if (const YAML::Node f = root["families"]) {
            if (!f.IsMap() || f.size() == 0) fail("families", text(f), "must be a non-empty mapping of family names");
            c.families.clear();
            for (const auto& kv : f) {
                const std::string name = kv.first.as<std::string>();
                const std::string key = "families." + name;
                StudyFamily fam;
                try {
                    fam = parse_study_family(name, source() + ": " + key);
                } catch (const Error&) {
                    fail(key, name,
                         "unknown family (allowed: passing_standing, corridor_oncoming, crossing, group, "
                         "cluttered_room)");
                }
                for (const auto& existing : c.families)
                    if (existing.family == fam) fail(key, name, "duplicate family");
                StudyFamilyParams p = StudyFamilyParams::defaults(fam);
                family(kv.second, key, p);
                c.families.push_back(p);
            }
        }
        c.validate();
        return c;
    }
};

}  // namespace

StudyConfig parse_study_config(std::string_view yaml_text, const std::string& source) {
    YAML::Node root;
    try {
        root = YAML::Load(std::string(yaml_text));
    } catch (const YAML::Exception& e) {
        throw Error(source + ": malformed YAML: " + e.what());
    }
    return StudyReader(source).read(root);
}

StudyConfig load_study_config(const std::string& path) {
    core::detail::require_regular_file_or_absent(path, path, "file");
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot open study config file");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_study_config(text.str(), path);
}

}  // namespace emonav::sim
