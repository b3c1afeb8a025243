#pragma once
/// \file
/// A study split over machines: shard K of N runs the episodes e with e % N == K (every condition of
/// each), writes them losslessly to a shard folder, and merge_study_shards() recombines a complete set of
/// shard folders into the rows and config of the whole study, from which the outputs are byte-identical to
/// a single-machine run (an episode's seed depends on the study seed and its index only, so a shard's
/// rows do not depend on N or on which machine ran it). docs/study.md, "Studies past one machine".

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "emonav_harness/study_config.hpp"
#include "emonav_harness/study_runner.hpp"

namespace emonav::sim {

/// Everything a shard folder holds: which shard of which study, and its rows.
struct StudyShardResult {
    StudyShard shard;
    std::string config_source;  ///< the study config file as given on the command line ("" = the built-in study)
    std::string config_yaml;    ///< its text ("" = the built-in study)
    int episodes = 0;           ///< the study's episodes after command-line overrides (all shards together)
    std::uint64_t seed = 0;     ///< the study seed after command-line overrides
    /// The shard's rows, episode-major, conditions in StudyConfig::conditions() order. wall_time_s is not
    /// kept.
    std::vector<StudyRow> rows;
};

/// The shard folder's file name: "study_shard.json".
inline constexpr std::string_view kStudyShardFile = "study_shard.json";

/// The study config of `result`: config_yaml parsed as load_study_config() would (or the built-in study),
/// then episodes and seed set. Throws emonav::Error as parse_study_config() does.
StudyConfig study_shard_config(const StudyShardResult& result);

/// study_shard.json text: {"format": "emonav-study-shard", "version": 1, "shard", "shards", "config":
/// {"source", "yaml", "episodes", "seed"}, "rows": [...]}; every double written so that it reads back to
/// the same bits (non-finite values as the strings "nan", "inf", "-inf").
std::string study_shard_json(const StudyShardResult& result);
/// Parses study_shard.json text; `source` names it in errors. Throws emonav::Error naming the source and
/// the field on malformed JSON, a wrong format or version, or a missing or mistyped field.
StudyShardResult parse_study_shard_json(std::string_view text, const std::string& source);

/// Writes DIR/study_shard.json and DIR/episodes.csv (the shard's rows, for a look), creating DIR.
/// Throws emonav::Error naming the file when it cannot be written.
void write_study_shard(const StudyShardResult& result, const std::string& dir);
/// Reads DIR/study_shard.json. Throws emonav::Error naming the file when it is missing or malformed.
StudyShardResult read_study_shard(const std::string& dir);

/// The whole study recombined from its shards.
struct MergedStudy {
    StudyConfig config;          ///< as the shards ran it
    std::vector<StudyRow> rows;  ///< episodes x conditions, row e * conditions + c, as run_study returns them
};

/// Reads and recombines shard folders. Throws emonav::Error naming the folders when they are not one
/// complete study: no folder, different studies (config, episodes, seed or shard count), a shard given
/// twice or missing, or rows that are missing, repeated or outside the shard.
MergedStudy merge_study_shards(const std::vector<std::string>& dirs);

}  // namespace emonav::sim
