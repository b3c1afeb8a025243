// The study configuration: defaults, validation, family names and ranges.
#include "emonav_harness/study_config.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "emonav/sim/laser_params.hpp"

namespace emonav::sim {

namespace {

// A uniform double in [0, 1) from the top 53 bits (the same on every standard library, unlike
// std::uniform_real_distribution).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

double StudyRange::draw(std::mt19937_64& rng) const { return lo + (hi - lo) * unit(rng); }

int StudyRange::draw_int(std::mt19937_64& rng) const {
    const long a = std::lround(lo), b = std::lround(hi);
    const long n = b - a + 1;
    const long k = std::min(n - 1, static_cast<long>(std::floor(unit(rng) * static_cast<double>(n))));
    return static_cast<int>(a + k);
}

void StudyRange::validate(std::string_view where, std::string_view field, double min, double max) const {
    std::ostringstream text;
    text << "[" << lo << ", " << hi << "]";
    require(std::isfinite(lo) && std::isfinite(hi) && lo <= hi, where, field, text.str(),
            "must be [lo, hi] with finite lo <= hi");
    std::ostringstream range;
    range << "must lie within [" << min << ", " << max << "]";
    require(lo >= min && hi <= max, where, field, text.str(), range.str());
}

std::string_view to_string(StudyFamily f) {
    switch (f) {
        case StudyFamily::passing_standing: return "passing_standing";
        case StudyFamily::corridor_oncoming: return "corridor_oncoming";
        case StudyFamily::crossing: return "crossing";
        case StudyFamily::group: return "group";
        case StudyFamily::cluttered_room: return "cluttered_room";
    }
    return "passing_standing";
}

StudyFamily parse_study_family(std::string_view text, std::string_view where) {
    for (std::size_t i = 0; i < kStudyFamilyCount; ++i) {
        const auto f = static_cast<StudyFamily>(i);
        if (text == to_string(f)) return f;
    }
    throw field_error(where, "family", text,
                      "expected passing_standing, corridor_oncoming, crossing, group or cluttered_room");
}

StudyFamilyParams StudyFamilyParams::defaults(StudyFamily family) {
    StudyFamilyParams p;
    p.family = family;
    switch (family) {
        case StudyFamily::passing_standing: break;  // 4-6 m room, person 3.5-6 m ahead, 0.2-0.9 m off the line
        case StudyFamily::corridor_oncoming:
            p.width = {2.6, 3.4};           // corridor_oncoming.yaml: 3.0 m
            p.lateral_offset = {0.0, 0.3};  // walker's offset from the corridor's centre line
            break;
        case StudyFamily::crossing:
            p.width = {6.0, 8.0};           // crossing.yaml: 8 m hall
            p.lateral_offset = {0.0, 0.0};  // unused
            break;
        case StudyFamily::group:
            p.width = {5.0, 7.0};
            p.person_distance = {4.0, 6.0};
            p.lateral_offset = {0.3, 1.5};  // group centre
            break;
        case StudyFamily::cluttered_room:
            p.width = {6.0, 8.0};  // cluttered_room.yaml: 10 x 8 m
            break;
    }
    return p;
}

void StudyFamilyParams::validate(std::string_view where) const {
    const std::string w = std::string(where) + "." + std::string(to_string(family));
    require(std::isfinite(weight) && weight >= 0.0, w, "weight", weight, "must be finite and >= 0");
    length.validate(w, "length", 4.0, 100.0);
    width.validate(w, "width", 2.0, 50.0);
    person_distance.validate(w, "person_distance", 1.0, 100.0);
    lateral_offset.validate(w, "lateral_offset", 0.0, 10.0);
    group_size.validate(w, "group_size", 2.0, 6.0);
    group_radius.validate(w, "group_radius", 0.3, 2.0);
    furniture.validate(w, "furniture", 0.0, 20.0);
    timing_jitter.validate(w, "timing_jitter", -30.0, 30.0);
    require(person_distance.hi <= length.lo - 1.5, w, "person_distance", person_distance.hi,
            "must end at least 1.5 m before the shortest length (" + std::to_string(length.lo) + " m)");
    if (family != StudyFamily::crossing && family != StudyFamily::corridor_oncoming)
        require(lateral_offset.hi <= 0.5 * width.lo - 0.4, w, "lateral_offset", lateral_offset.hi,
                "must keep the person 0.4 m inside the narrowest room (width / 2 - 0.4)");
    if (family == StudyFamily::corridor_oncoming)
        require(lateral_offset.hi <= 0.5 * width.lo - 0.35, w, "lateral_offset", lateral_offset.hi,
                "must keep the walker inside the narrowest corridor (width / 2 - 0.35)");
}

std::string_view to_string(StudyConditionKind k) {
    switch (k) {
        case StudyConditionKind::aware: return "aware";
        case StudyConditionKind::blind: return "blind";
        case StudyConditionKind::noisy: return "noisy";
    }
    return "aware";
}

std::string StudyCondition::label() const {
    if (kind != StudyConditionKind::noisy) return std::string(to_string(kind));
    std::ostringstream os;
    os << "noisy_" << accuracy;
    return os.str();
}

std::vector<StudyFamilyParams> StudyConfig::default_families() {
    std::vector<StudyFamilyParams> out;
    for (std::size_t i = 0; i < kStudyFamilyCount; ++i)
        out.push_back(StudyFamilyParams::defaults(static_cast<StudyFamily>(i)));
    return out;
}

std::vector<StudyCondition> StudyConfig::conditions() const {
    std::vector<StudyCondition> out{{StudyConditionKind::aware, 1.0}, {StudyConditionKind::blind, 1.0}};
    std::vector<double> noisy;
    for (double a : accuracies)
        if (a < 1.0) noisy.push_back(a);
    std::sort(noisy.begin(), noisy.end(), std::greater<double>());
    noisy.erase(std::unique(noisy.begin(), noisy.end()), noisy.end());
    for (double a : noisy) out.push_back({StudyConditionKind::noisy, a});
    return out;
}

void StudyConfig::validate() const {
    const std::string w = source.empty() ? "StudyConfig" : source;
    require(episodes >= 1 && episodes <= 10000000, w, "episodes", episodes, "must be in [1, 1e7]");
    require(!accuracies.empty(), w, "accuracies", "[]", "must list at least one accuracy");
    for (double a : accuracies)
        require(std::isfinite(a) && a > 0.0 && a <= 1.0, w, "accuracies", a, "must be in (0, 1]");
    require(!emotions.empty(), w, "emotions", "[]", "must list at least one emotion");
    for (auto e : emotions)
        require(e != proxemics::Emotion::unknown, w, "emotions", to_string(e), "must be happy, neutral or angry");
    double age_sum = 0.0;
    for (double a : age_weights) {
        require(std::isfinite(a) && a >= 0.0, w, "ages", a, "weights must be finite and >= 0");
        age_sum += a;
    }
    require(age_sum > 0.0, w, "ages", age_sum, "weights must not all be 0");
    walker_speed.validate(w, "walker_speed", 0.1, 2.5);
    laser_noise.validate(w, "laser_noise", 0.0, 0.5);
    require(std::isfinite(duration) && duration >= 5.0 && duration <= 3600.0, w, "duration", duration,
            "must be in [5, 3600] s");
    require(std::isfinite(map_resolution) && map_resolution >= 0.01 && map_resolution <= 0.2, w, "map_resolution",
            map_resolution, "must be in [0.01, 0.2] m");
    (void)LaserParams::from_preset(laser, w + ": laser");
    require(bootstrap_resamples >= 100 && bootstrap_resamples <= 1000000, w, "bootstrap_resamples", bootstrap_resamples,
            "must be in [100, 1e6]");
    require(!families.empty(), w, "families", "{}", "must list at least one family");
    double weight_sum = 0.0;
    for (std::size_t i = 0; i < families.size(); ++i) {
        families[i].validate(w + ": families");
        for (std::size_t j = 0; j < i; ++j)
            require(families[j].family != families[i].family, w, "families", to_string(families[i].family),
                    "listed twice");
        weight_sum += families[i].weight;
    }
    require(weight_sum > 0.0, w, "families", weight_sum, "weights must not all be 0");
}

}  // namespace emonav::sim
