// Inline definitions of emonav/perception/random_forest.hpp, which includes this file at its end: not for
// direct use. Evaluation only: training is compiled into emonav::emonav (src/perception/forest_training.cpp),
// the model files into emonav::io (src/perception/forest_file.cpp).
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/perception/random_forest.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>

#include "emonav/core/error.hpp"

namespace emonav::perception {
EMONAV_INLINE void ForestParams::validate() const {
    constexpr std::string_view s = "ForestParams";
    require(trees >= 1, s, "trees", trees, "must be >= 1");
    require(max_depth >= 1 && max_depth <= 64, s, "max_depth", max_depth, "must be in [1, 64]");
    require(min_samples_split >= 2, s, "min_samples_split", min_samples_split, "must be >= 2");
    require(min_samples_leaf >= 1, s, "min_samples_leaf", min_samples_leaf, "must be >= 1");
    require(features_per_split >= 0, s, "features_per_split", features_per_split, "must be >= 0");
    require(threads >= 1, s, "threads", threads, "must be >= 1");
    for (int f : active_features) require(f >= 0, s, "active_features", f, "must be >= 0");
}

EMONAV_INLINE void RandomForest::set_decision_threshold(double threshold) {
    require(threshold >= 0.0 && threshold <= 1.0, "RandomForest", "decision_threshold", threshold,
            "must lie in [0, 1]");
    decision_threshold_ = threshold;
}

EMONAV_INLINE void RandomForest::set_description(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    description_ = std::move(text);
}

EMONAV_INLINE void RandomForest::build_walk() {
    walk_.resize(nodes_.size() + 1);
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        const Node& n = nodes_[i];
        walk_[i] = n.feature >= 0 ? WalkNode{n.value, static_cast<std::uint32_t>(n.feature) |
                                                          ((n.left - static_cast<std::uint32_t>(i)) << 8)}
                                  : WalkNode{n.value, 0u};
    }
    walk_.back() = {0.0f, 0u};  // the parking leaf of predict_batch (value 0)
    walk_roots_.assign(roots_.begin(), roots_.end());
    walk_roots_.push_back(static_cast<std::uint32_t>(nodes_.size()));
}

EMONAV_INLINE void RandomForest::predict_batch(const float* x, std::size_t rows, std::size_t stride, float* out) const {
    // Each of kLanes lanes walks one row through every tree in order, so that its sum adds the leaves in
    // tree order as predict() does (bit-identical). A lane at a leaf adds its value and jumps to the next
    // tree's root within the same step, without a branch; a lane whose row has seen every tree parks on
    // the zero leaf at walk_roots_[trees] and takes the next row. Unlike walking all lanes through one tree
    // (the slowest lane sets the pace), no lane waits: the steps are the rows' own path lengths.
    constexpr std::size_t kLanes = 8;  // independent walks in flight; more spill registers
    const WalkNode* w = walk_.data();
    const std::uint32_t* roots = walk_roots_.data();
    const auto trees = static_cast<std::uint32_t>(roots_.size());
    const float n = static_cast<float>(trees);
    std::uint32_t node[kLanes], tree[kLanes];
    std::size_t row[kLanes];
    const float* xs[kLanes];
    float sum[kLanes];
    std::size_t next = 0, active = 0;
    auto start_row = [&](std::size_t k) {
        if (next < rows) {
            row[k] = next;
            xs[k] = x + next * stride;
            node[k] = roots[0];
            tree[k] = 0;
            ++next;
            ++active;
        } else {
            row[k] = rows;  // parked
            xs[k] = x;
            node[k] = roots[trees];
            tree[k] = trees;
        }
        sum[k] = 0.0f;
    };
    for (std::size_t k = 0; k < kLanes; ++k) start_row(k);
    while (active > 0) {
        std::uint32_t finished = 0;
        for (std::size_t k = 0; k < kLanes; ++k) {
            const WalkNode wn = w[node[k]];
            const std::uint32_t offset = wn.link >> 8;
            const bool leaf = offset == 0;
            sum[k] += leaf ? wn.threshold : 0.0f;  // + 0.0f leaves a non-negative sum unchanged
            const std::uint32_t child = node[k] + offset + (xs[k][wn.link & 0xFFu] > wn.threshold ? 1u : 0u);
            tree[k] = std::min(tree[k] + (leaf ? 1u : 0u), trees);
            node[k] = leaf ? roots[tree[k]] : child;
            finished |= (tree[k] == trees && row[k] < rows) ? 1u : 0u;
        }
        if (!finished) continue;
        for (std::size_t k = 0; k < kLanes; ++k) {
            if (tree[k] != trees || row[k] >= rows) continue;
            out[row[k]] = sum[k] / n;
            --active;
            start_row(k);
        }
    }
}

EMONAV_INLINE float RandomForest::vote_fraction(const float* x) const {
    std::size_t votes = 0;
    for (std::uint32_t r : roots_) votes += detail::walk(nodes_.data(), r, x) > 0.5f ? 1 : 0;
    return static_cast<float>(votes) / static_cast<float>(roots_.size());
}

}  // namespace emonav::perception
