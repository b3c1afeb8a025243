// A study over several machines: the shard folder's study_shard.json (lossless rows and the study they
// belong to), and the merge of a complete set of shards back into the whole study's rows.
#include "emonav_harness/study_shard.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "emonav/core/error.hpp"
#include "emonav/report/figures.hpp"
#include "emonav_harness/study_analysis.hpp"

namespace emonav::sim {

namespace {

using nlohmann::json;

constexpr std::string_view kFormat = "emonav-study-shard";
constexpr int kVersion = 1;

/// A double as JSON: a number when finite (nlohmann writes the shortest text that reads back to the same
/// bits), else "nan", "inf" or "-inf".
json number(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return v;
}

/// Reads fields of one JSON object, naming the file and the field in every error.
class FieldReader {
public:
    FieldReader(const json& object, std::string source, std::string prefix)
        : object_(object), source_(std::move(source)), prefix_(std::move(prefix)) {
        if (!object_.is_object())
            throw field_error(source_, prefix_.empty() ? "document" : prefix_, "not an object",
                              "expected a JSON object");
    }

    const json& at(const char* key) const {
        const auto it = object_.find(key);
        if (it == object_.end()) throw field_error(source_, name(key), "missing", "required field is absent");
        return *it;
    }
    std::string text(const char* key) const {
        const json& v = at(key);
        if (!v.is_string()) throw field_error(source_, name(key), v.dump(), "expected a string");
        return v.get<std::string>();
    }
    long long integer(const char* key, long long min, long long max) const {
        const json& v = at(key);
        if (!v.is_number_integer()) throw field_error(source_, name(key), v.dump(), "expected an integer");
        const long long x = v.get<long long>();
        if (x < min || x > max)
            throw field_error(source_, name(key), x,
                              "must lie in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
        return x;
    }
    std::uint64_t unsigned_integer(const char* key) const {
        const json& v = at(key);
        if (!v.is_number_unsigned()) throw field_error(source_, name(key), v.dump(), "expected an integer >= 0");
        return v.get<std::uint64_t>();
    }
    bool boolean(const char* key) const {
        const json& v = at(key);
        if (!v.is_boolean()) throw field_error(source_, name(key), v.dump(), "expected true or false");
        return v.get<bool>();
    }
    double real(const char* key) const {
        const json& v = at(key);
        if (v.is_number()) return v.get<double>();
        if (v.is_string()) {
            const std::string s = v.get<std::string>();
            if (s == "nan") return std::nan("");
            if (s == "inf") return HUGE_VAL;
            if (s == "-inf") return -HUGE_VAL;
        }
        throw field_error(source_, name(key), v.dump(), "expected a number (or \"nan\", \"inf\", \"-inf\")");
    }
    template <typename Parse>
    auto named(const char* key, Parse parse) const {
        const std::string s = text(key);
        return parse(s, source_ + ": " + name(key));
    }

private:
    std::string name(const char* key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

    const json& object_;
    std::string source_;
    std::string prefix_;
};

StudyConditionKind parse_condition_kind(std::string_view text, const std::string& where) {
    for (StudyConditionKind k : {StudyConditionKind::aware, StudyConditionKind::blind, StudyConditionKind::noisy})
        if (text == to_string(k)) return k;
    throw field_error(where, "condition", std::string(text), "expected aware, blind or noisy");
}

json row_json(const StudyRow& r) {
    return json{{"episode", r.episode},
                {"family", std::string(to_string(r.family))},
                {"seed", r.seed},
                {"emotion", std::string(to_string(r.emotion))},
                {"age", std::string(to_string(r.age))},
                {"people", r.people},
                {"walker_speed_mps", number(r.walker_speed)},
                {"laser_noise_m", number(r.laser_noise)},
                {"condition", std::string(to_string(r.condition))},
                {"accuracy", number(r.accuracy)},
                {"reached_goal", r.reached_goal},
                {"collisions", r.collisions},
                {"person_collisions", r.person_collisions},
                {"max_sii", number(r.max_sii)},
                {"violation", r.violation},
                {"phys_violation", r.phys_violation},
                {"path_length_m", number(r.path_length_m)},
                {"straight_m", number(r.straight_m)},
                {"time_s", number(r.time_s)},
                {"min_center_distance_m", number(r.min_center_distance_m)},
                {"min_surface_distance_m", number(r.min_surface_distance_m)},
                {"time_above_threshold_s", number(r.time_above_threshold_s)},
                {"true_zone_entries", r.true_zone_entries},
                {"plan_failures", r.plan_failures}};
}

StudyRow parse_row(const json& j, const std::string& source, std::size_t index) {
    constexpr long long kMaxInt = 2147483647;
    const FieldReader f(j, source, "rows[" + std::to_string(index) + "]");
    StudyRow r;
    r.episode = static_cast<int>(f.integer("episode", 0, kMaxInt));
    r.family = f.named("family", [](const std::string& s, const std::string& w) { return parse_study_family(s, w); });
    r.seed = f.unsigned_integer("seed");
    r.emotion =
        f.named("emotion", [](const std::string& s, const std::string& w) { return proxemics::parse_emotion(s, w); });
    r.age = f.named("age", [](const std::string& s, const std::string& w) { return proxemics::parse_age_group(s, w); });
    r.people = static_cast<int>(f.integer("people", 0, kMaxInt));
    r.walker_speed = f.real("walker_speed_mps");
    r.laser_noise = f.real("laser_noise_m");
    r.condition = f.named("condition", parse_condition_kind);
    r.accuracy = f.real("accuracy");
    r.reached_goal = f.boolean("reached_goal");
    r.collisions = static_cast<int>(f.integer("collisions", 0, kMaxInt));
    r.person_collisions = static_cast<int>(f.integer("person_collisions", 0, kMaxInt));
    r.max_sii = f.real("max_sii");
    r.violation = f.boolean("violation");
    r.phys_violation = f.boolean("phys_violation");
    r.path_length_m = f.real("path_length_m");
    r.straight_m = f.real("straight_m");
    r.time_s = f.real("time_s");
    r.min_center_distance_m = f.real("min_center_distance_m");
    r.min_surface_distance_m = f.real("min_surface_distance_m");
    r.time_above_threshold_s = f.real("time_above_threshold_s");
    r.true_zone_entries = static_cast<int>(f.integer("true_zone_entries", 0, kMaxInt));
    r.plan_failures = static_cast<int>(f.integer("plan_failures", 0, kMaxInt));
    return r;
}

/// The index of `row`'s condition in `conditions`, or -1.
int condition_index(const StudyRow& row, const std::vector<StudyCondition>& conditions) {
    for (std::size_t c = 0; c < conditions.size(); ++c)
        if (conditions[c].kind == row.condition && conditions[c].accuracy == row.accuracy) return static_cast<int>(c);
    return -1;
}

}  // namespace

StudyConfig study_shard_config(const StudyShardResult& result) {
    StudyConfig config = result.config_source.empty() && result.config_yaml.empty()
                             ? StudyConfig{}
                             : parse_study_config(result.config_yaml, result.config_source);
    config.episodes = result.episodes;
    config.seed = result.seed;
    return config;
}

std::string study_shard_json(const StudyShardResult& result) {
    json rows = json::array();
    for (const StudyRow& r : result.rows) rows.push_back(row_json(r));
    const json doc{{"format", std::string(kFormat)},
                   {"version", kVersion},
                   {"shard", result.shard.index},
                   {"shards", result.shard.count},
                   {"config",
                    {{"source", result.config_source},
                     {"yaml", result.config_yaml},
                     {"episodes", result.episodes},
                     {"seed", result.seed}}},
                   {"rows", std::move(rows)}};
    return doc.dump(1) + "\n";
}

StudyShardResult parse_study_shard_json(std::string_view text, const std::string& source) {
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::exception& e) {
        throw Error(source + ": malformed JSON: " + e.what());
    }
    const FieldReader top(doc, source, "");
    if (top.text("format") != kFormat)
        throw field_error(source, "format", top.text("format"),
                          "not an emonav study shard (expected emonav-study-shard)");
    top.integer("version", kVersion, kVersion);
    StudyShardResult result;
    result.shard.count = static_cast<int>(top.integer("shards", 1, 100000));
    result.shard.index = static_cast<int>(top.integer("shard", 0, result.shard.count - 1));
    const FieldReader config(top.at("config"), source, "config");
    result.config_source = config.text("source");
    result.config_yaml = config.text("yaml");
    result.episodes = static_cast<int>(config.integer("episodes", 1, 10000000));
    result.seed = config.unsigned_integer("seed");
    const json& rows = top.at("rows");
    if (!rows.is_array()) throw field_error(source, "rows", "not a list", "expected a JSON array");
    result.rows.reserve(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) result.rows.push_back(parse_row(rows[i], source, i));
    return result;
}

void write_study_shard(const StudyShardResult& result, const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error(dir + ": cannot create output folder: " + ec.message());
    const std::filesystem::path d(dir);
    report::write_text_file((d / kStudyShardFile).string(), study_shard_json(result));
    report::write_text_file((d / "episodes.csv").string(), study_csv(result.rows));
}

StudyShardResult read_study_shard(const std::string& dir) {
    const std::string path = (std::filesystem::path(dir) / kStudyShardFile).string();
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path + ": cannot open study shard file (is " + dir + " the --out folder of a study --shard run?)");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_study_shard_json(text.str(), path);
}

MergedStudy merge_study_shards(const std::vector<std::string>& dirs) {
    if (dirs.empty()) throw Error("study merge: no shard folders given");
    std::vector<StudyShardResult> shards;
    shards.reserve(dirs.size());
    for (const std::string& d : dirs) shards.push_back(read_study_shard(d));

    const StudyShardResult& first = shards.front();
    std::map<int, std::string> seen;  // shard index -> folder
    for (std::size_t i = 0; i < shards.size(); ++i) {
        const StudyShardResult& s = shards[i];
        const bool same = s.shard.count == first.shard.count && s.config_source == first.config_source &&
                          s.config_yaml == first.config_yaml && s.episodes == first.episodes && s.seed == first.seed;
        if (!same)
            throw Error("study merge: " + dirs[i] + " (shard " + s.shard.label() + ", " + std::to_string(s.episodes) +
                        " episodes, seed " + std::to_string(s.seed) + ") is not from the same study as " + dirs[0] +
                        " (shard " + first.shard.label() + ", " + std::to_string(first.episodes) + " episodes, seed " +
                        std::to_string(first.seed) + "), or their configs differ");
        const auto [it, added] = seen.emplace(s.shard.index, dirs[i]);
        if (!added)
            throw Error("study merge: shard " + s.shard.label() + " is given twice: " + it->second + " and " + dirs[i]);
    }
    for (int k = 0; k < first.shard.count; ++k)
        if (seen.count(k) == 0)
            throw Error("study merge: shard " + std::to_string(k) + "/" + std::to_string(first.shard.count) +
                        " is missing (given: " + std::to_string(shards.size()) + " of " +
                        std::to_string(first.shard.count) + " shards)");

    MergedStudy merged;
    merged.config = study_shard_config(first);
    merged.config.validate();
    const std::vector<StudyCondition> conditions = merged.config.conditions();
    const std::size_t nc = conditions.size();
    const std::size_t total = static_cast<std::size_t>(merged.config.episodes) * nc;
    merged.rows.assign(total, StudyRow{});
    std::vector<char> filled(total, 0);
    for (std::size_t i = 0; i < shards.size(); ++i) {
        for (const StudyRow& r : shards[i].rows) {
            const int c = condition_index(r, conditions);
            if (r.episode >= merged.config.episodes || c < 0 || !shards[i].shard.contains(r.episode))
                throw Error("study merge: " + dirs[i] + ": a row (episode " + std::to_string(r.episode) +
                            ", condition " + std::string(to_string(r.condition)) + ") does not belong to shard " +
                            shards[i].shard.label() + " of this study");
            const std::size_t slot = static_cast<std::size_t>(r.episode) * nc + static_cast<std::size_t>(c);
            if (filled[slot])
                throw Error("study merge: " + dirs[i] + ": episode " + std::to_string(r.episode) + " under " +
                            conditions[static_cast<std::size_t>(c)].label() + " appears twice");
            filled[slot] = 1;
            merged.rows[slot] = r;
        }
    }
    const auto hole = std::find(filled.begin(), filled.end(), 0);
    if (hole != filled.end()) {
        const std::size_t slot = static_cast<std::size_t>(hole - filled.begin());
        const int e = static_cast<int>(slot / nc);
        throw Error("study merge: episode " + std::to_string(e) + " under " + conditions[slot % nc].label() +
                    " is missing from shard " + seen[e % first.shard.count]);
    }
    return merged;
}

}  // namespace emonav::sim
