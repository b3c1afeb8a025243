#pragma once
/// \file
/// A binary random-forest classifier: CART trees with Gini impurity on bootstrap samples, a random subset
/// of features per split, class balancing, out-of-bag estimate; compact flat-array inference; a
/// documented, versioned text file format (docs/perception.md).

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "emonav/core/error.hpp"

namespace emonav::perception {

/// Training samples: a row-major matrix of float features and a 0/1 label per row.
struct TrainingSet {
    std::size_t dims = 0;         ///< features per row
    std::vector<float> x;         ///< rows * dims values, row-major
    std::vector<std::uint8_t> y;  ///< 0 (negative) or 1 (positive) per row

    std::size_t rows() const { return y.size(); }
    const float* row(std::size_t i) const { return x.data() + i * dims; }
    /// Appends one row of `dims` values.
    void add(const float* features, std::uint8_t label) {
        x.insert(x.end(), features, features + dims);
        y.push_back(label);
    }
};

/// How class imbalance is compensated.
enum class ClassBalance : std::uint8_t {
    none,      ///< every sample weighs 1
    weighted,  ///< sample weight N / (2 N_c) for class c over the training set (sklearn "balanced")
};

/// Forest training parameters. Defaults follow leg_tracker's forest (angusleigh/leg_tracker,
/// train_leg_detector.cpp: 100 trees, depth 20, min sample count 2) unless noted.
struct ForestParams {
    int trees = 100;            ///< [trees] number of trees; leg_tracker 100. >= 1
    int max_depth = 20;         ///< [levels] maximum depth (root = 0); leg_tracker 20. >= 1, <= 64
    int min_samples_split = 2;  ///< [samples] a node with fewer distinct in-bag samples is a leaf; leg_tracker 2. >= 2
    int min_samples_leaf = 1;   ///< [samples] each child needs at least this many; sklearn default 1. >= 1
    /// [features] features tried per split; 0 = round(sqrt(active features)) (sklearn's default;
    /// leg_tracker uses 2). >= 0
    int features_per_split = 0;
    bool bootstrap = true;  ///< draw each tree's sample with replacement (size N); else use all rows
    ClassBalance balance = ClassBalance::weighted;  ///< emonav default; leg_tracker undersamples negatives 1/50
    std::uint64_t seed = 42;                        ///< RNG seed; tree t uses a stream derived from (seed, t)
    int threads = 1;                                ///< worker threads (>= 1); results do not depend on it
    bool out_of_bag = true;                         ///< compute the out-of-bag estimate (needs bootstrap)
    std::vector<int> active_features;               ///< columns the trees may split on; empty = all

    /// Throws emonav::Error naming ForestParams, the field and the value when out of range.
    void validate() const;
};

/// Out-of-bag estimate: each sample scored only by the trees that did not see it.
struct OutOfBag {
    std::size_t scored = 0;          ///< samples that were out of bag for at least one tree
    double accuracy = 0.0;           ///< at p > 0.5 over the scored samples
    std::vector<float> probability;  ///< per training row; NaN when never out of bag
};

/// A trained forest. Inference walks flat node arrays; predict() is const and thread-safe.
class RandomForest {
public:
    /// One node: internal when feature >= 0 (x[feature] <= value goes to `left`, else left + 1), a leaf
    /// when feature < 0 (value = positive-class probability in [0, 1]). `left` indexes nodes() (the whole
    /// forest's array); in the file it is stored relative to the tree's root.
    struct Node {
        std::int32_t feature = -1;
        float value = 0.0f;
        std::uint32_t left = 0;
    };

    RandomForest() = default;

    /// Trains on `data` (at most 255 features). Throws emonav::Error on invalid params, an empty set, rows without both
    /// classes, labels other than 0/1, non-finite features, or an active feature index out of range. Deterministic for
    /// a given (data, params without threads). Compiled: link emonav::emonav.
    static RandomForest train(const TrainingSet& data, const ForestParams& params, OutOfBag* oob = nullptr);
    /// As train(data, params, oob), calling `on_tree(trees_done, trees_total)` after each tree (from the
    /// training threads, never concurrently) so that a caller can show progress. The forest is the same;
    /// throws like the overload above. `on_tree` must not throw (it runs on the training threads).
    static RandomForest train(const TrainingSet& data, const ForestParams& params, OutOfBag* oob,
                              const std::function<void(std::size_t done, std::size_t total)>& on_tree);

    /// Positive-class probability of one sample: the mean over trees of the leaf's (weighted) positive
    /// fraction. `x` must hold input_count() values. Precondition: !empty().
    float predict(const float* x) const;

    /// predict() for `rows` samples at x + r * stride (stride >= input_count()), into out[0 .. rows).
    /// Faster than repeated predict() (eight samples walked together, each through all trees in order)
    /// and bit-identical to it. `out` is caller-owned; no allocation.
    void predict_batch(const float* x, std::size_t rows, std::size_t stride, float* out) const;

    /// Fraction of trees whose leaf probability is > 0.5 (OpenCV-style vote), for comparison.
    float vote_fraction(const float* x) const;

    bool empty() const { return roots_.empty(); }
    std::size_t tree_count() const { return roots_.size(); }
    std::size_t node_count() const { return nodes_.size(); }
    /// Length of the feature vectors the forest expects.
    std::size_t input_count() const { return inputs_; }
    /// Free-form description stored with the model (one line, e.g. training command and seed).
    const std::string& description() const { return description_; }
    void set_description(std::string text);
    /// The decision threshold that goes with the model: a sample is positive when its probability is
    /// > this. Chosen on held-out recordings by `legs train` (0.5 for a forest that was not calibrated,
    /// e.g. a version 1 file). Stored in the model file.
    double decision_threshold() const { return decision_threshold_; }
    /// Sets decision_threshold(); throws emonav::Error unless it lies in [0, 1].
    void set_decision_threshold(double threshold);

    /// Writes the forest in the emonav_forest version 2 text format. Throws emonav::Error when empty.
    /// save and load are compiled: link emonav::io.
    void save(std::ostream& out) const;
    /// Saves to a file; throws emonav::Error when it cannot be written.
    void save(const std::string& path) const;
    /// Reads a forest. `name` prefixes error messages. Throws emonav::Error (with the line number) on a
    /// bad magic, unsupported version, truncation, malformed number, a node index or feature out of range,
    /// a non-finite threshold, a leaf value outside [0, 1], more than 255 inputs, or `expected_inputs` (when non-zero)
    /// not matching the file's input count. The forest is built in a temporary: nothing half-loaded escapes.
    static RandomForest load(std::istream& in, std::string_view name, std::size_t expected_inputs = 0);
    /// Loads from a file (see above); throws emonav::Error when it cannot be opened.
    static RandomForest load(const std::string& path, std::size_t expected_inputs = 0);

    const std::vector<Node>& nodes() const { return nodes_; }
    const std::vector<std::uint32_t>& roots() const { return roots_; }

private:
    /// Inference layout (walk_[i] for nodes_[i]): an internal node keeps its threshold and, packed into
    /// `link`, its feature (low 8 bits) and the offset to its left child (high 24 bits, >= 1); a leaf
    /// keeps its value in `threshold` and link 0.
    struct WalkNode {
        float threshold;
        std::uint32_t link;
    };
    /// One step from internal node i of `w` towards its leaf; a NaN feature goes left.
    static std::uint32_t step(const WalkNode* w, std::uint32_t i, const float* x) {
        const std::uint32_t link = w[i].link;
        return i + (link >> 8) + (x[link & 0xFFu] > w[i].threshold ? 1u : 0u);
    }
    void build_walk();

    std::size_t inputs_ = 0;
    std::vector<WalkNode> walk_;             ///< nodes_.size() + 1: the last is a leaf of value 0
    std::vector<std::uint32_t> walk_roots_;  ///< roots_, then the index of that last leaf
    std::vector<Node> nodes_;                ///< all trees' nodes; tree t starts at roots_[t]
    std::vector<std::uint32_t> roots_;       ///< offset of each tree's root in nodes_
    std::string description_;
    double decision_threshold_ = 0.5;
};

// Inline in either build mode (emonav/core/inline.hpp): a caller's loop over samples inlines it.
inline float RandomForest::predict(const float* x) const {
    float sum = 0.0f;
    const WalkNode* w = walk_.data();
    for (std::size_t t = 0; t < roots_.size(); ++t) {
        std::uint32_t i = roots_[t];
        while (w[i].link >> 8) i = step(w, i, x);
        sum += w[i].threshold;  // a leaf keeps its value there
    }
    return sum / static_cast<float>(roots_.size());
}

namespace detail {

/// The value of the leaf that `x` reaches from node `i` of a tree stored as `nodes`: inline in either build
/// mode, as it is the inner loop of prediction and of training's out-of-bag votes.
inline float walk(const RandomForest::Node* nodes, std::uint32_t i, const float* x) {
    while (nodes[i].feature >= 0) i = nodes[i].left + (x[nodes[i].feature] > nodes[i].value ? 1u : 0u);
    return nodes[i].value;
}

}  // namespace detail

}  // namespace emonav::perception

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/perception/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/perception/impl/random_forest.hpp"
#endif
