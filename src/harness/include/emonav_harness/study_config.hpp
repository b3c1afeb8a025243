#pragma once
/// \file
/// The configuration of a randomized study: which scenario families are drawn (with weights and the ranges
/// of their random geometry), what varies per episode (emotion, age group, walker speed, laser noise), the
/// conditions every episode is run under, and how the loop is set up. Plain data with defaults (the
/// built-in default study, docs/study.md); load_study_config() reads the YAML form.

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "emonav/proxemics/person.hpp"
#include "emonav/sim/runner.hpp"

namespace emonav::sim {

/// A closed interval [lo, hi] a value is drawn from uniformly (lo == hi: that value).
struct StudyRange {
    double lo = 0.0;
    double hi = 0.0;
    /// A uniform draw in [lo, hi] from `rng`.
    double draw(std::mt19937_64& rng) const;
    /// A uniform integer draw in [round(lo), round(hi)] from `rng`.
    int draw_int(std::mt19937_64& rng) const;
    /// Throws emonav::Error naming `where` and `field` unless lo and hi are finite, lo <= hi, and both lie
    /// in [min, max].
    void validate(std::string_view where, std::string_view field, double min, double max) const;
};

/// The scenario families of a study (docs/study.md describes each one's geometry).
enum class StudyFamily : std::uint8_t {
    passing_standing,   ///< a standing person beside the robot's straight line
    corridor_oncoming,  ///< a social-force walker coming towards the robot in a corridor
    crossing,           ///< a social-force walker crossing the robot's line
    group,              ///< a standing F-formation group of 2 to 4 people near the line
    cluttered_room,     ///< tables and chairs and one standing person near the line
};
/// Number of StudyFamily values.
constexpr std::size_t kStudyFamilyCount = 5;
/// "passing_standing" | "corridor_oncoming" | "crossing" | "group" | "cluttered_room".
std::string_view to_string(StudyFamily f);
/// Parses a family name; throws emonav::Error naming `where` otherwise.
StudyFamily parse_study_family(std::string_view text, std::string_view where = "family");

/// One family's weight and random geometry. The robot always drives along +x from (1, width / 2) over
/// `length`; which ranges a family reads is listed in docs/study.md (others are ignored by it).
struct StudyFamilyParams {
    StudyFamily family = StudyFamily::passing_standing;
    double weight = 1.0;                   ///< [-] relative probability of the family, >= 0
    StudyRange length{8.0, 12.0};          ///< [m] start-to-goal distance (episodes of 8-12 m)
    StudyRange width{4.0, 6.0};            ///< [m] room or corridor width
    StudyRange person_distance{3.5, 6.0};  ///< [m] along the line from the start to the person / group / crossing point
    StudyRange lateral_offset{0.2, 0.9};   ///< [m] person's (group centre's) offset from the line; random side
    StudyRange group_size{2.0, 4.0};       ///< [people] group family only
    StudyRange group_radius{0.45, 0.65};   ///< [m] F-formation radius (people on a circle facing its centre)
    StudyRange furniture{3.0, 6.0};        ///< [pieces] cluttered_room only: tables and chairs
    StudyRange timing_jitter{
        -2.0, 2.0};  ///< [s] crossing only: walker's arrival at the crossing point relative to the robot's

    /// The defaults of `family` (docs/study.md: widths and offsets per family).
    static StudyFamilyParams defaults(StudyFamily family);
    /// Throws emonav::Error naming `where` and the field.
    void validate(std::string_view where = "StudyFamilyParams") const;
};

/// The conditions an episode is run under, paired (same scenario, geometry and seed).
enum class StudyConditionKind : std::uint8_t {
    aware,  ///< every person's emotion_known = true, recogniser accuracy 1
    blind,  ///< emotion_known = false: the robot plans with the neutral radius
    noisy,  ///< emotion_known = true with a recogniser of accuracy < 1 (RunnerParams::emotion_accuracy)
};
/// "aware" | "blind" | "noisy".
std::string_view to_string(StudyConditionKind k);

/// One condition.
struct StudyCondition {
    StudyConditionKind kind = StudyConditionKind::aware;
    double accuracy = 1.0;  ///< [-] recogniser accuracy (1 for aware and blind)
    /// "aware", "blind" or "noisy_0.85".
    std::string label() const;
};

/// A whole study.
struct StudyConfig {
    std::string source;      ///< the file it was loaded from ("" = built in)
    int episodes = 200;      ///< [-] episodes (each run under every condition), >= 1
    std::uint64_t seed = 1;  ///< study seed; episode i's seed derives from (seed, i) only
    /// Recogniser accuracies [-] in (0, 1]; 1.0 is the aware condition, each value below 1 adds a noisy
    /// condition. Default 1.0, 0.85 (an emotion recogniser on Pepper in related work) and 0.6. Blind always runs.
    std::vector<double> accuracies{1.0, 0.85, 0.6};
    std::vector<proxemics::Emotion> emotions{proxemics::Emotion::happy, proxemics::Emotion::neutral,
                                             proxemics::Emotion::angry};  ///< drawn uniformly per episode
    /// Age-group weights [-] child, adult, elderly (drawn per person). Default 0.2 / 0.6 / 0.2 (engineering
    /// choice: mostly adults, every group present).
    std::array<double, 3> age_weights{0.2, 0.6, 0.2};
    StudyRange walker_speed{0.6, 1.3};    ///< [m/s] desired speed of walkers; engineering choice around and below
                                          ///< pedsim's mean 1.34 m/s (indoors, people slow down)
    StudyRange laser_noise{0.005, 0.02};  ///< [m] laser range noise std (Gazebo Hokuyo 0.01)
    double duration = 40.0;               ///< [s] episode time limit (12 m at 0.5 m/s is 24 s, plus detours)
    double map_resolution = 0.05;         ///< [m] planner grid resolution
    std::string laser = "dense";          ///< laser preset: dense | pepper
    PeopleSource people_source =
        PeopleSource::ground_truth;                       ///< study default: noisy ground truth (docs/study.md: speed)
    LocalPlanner local_planner = LocalPlanner::follower;  ///< study default: the carrot follower
    std::string
        leg_model;  ///< forest file for the detector ("" = the shipped model, perception::default_leg_model_path())
    int bootstrap_resamples = 2000;  ///< bootstrap resamples of the confidence intervals, >= 100
    /// The families (only those listed are drawn; weight 0 disables one). Default: all five, weight 1.
    std::vector<StudyFamilyParams> families = default_families();

    /// All five families with their defaults.
    static std::vector<StudyFamilyParams> default_families();
    /// The conditions in output order: aware, blind, then noisy by decreasing accuracy.
    std::vector<StudyCondition> conditions() const;
    /// Throws emonav::Error naming `source` (or "StudyConfig") and the field.
    void validate() const;
};

/// The format version of study YAML files this emonav reads; a study file states it as `version: 1`.
inline constexpr int kStudyConfigVersion = 1;

/// Loads a study YAML file (format in docs/study.md) on top of the defaults. Throws emonav::Error naming
/// the file and the key on unreadable files, an empty file (or one with only comments), a missing or
/// other `version:`, malformed YAML, unknown keys and bad values: a config states what it is, so that a
/// file cut off before its first key cannot pass as the default study.
StudyConfig load_study_config(const std::string& path);
/// Parses study YAML text; `source` names it in error messages.
StudyConfig parse_study_config(std::string_view yaml_text, const std::string& source = "<string>");

}  // namespace emonav::sim
