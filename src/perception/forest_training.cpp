// Random forest training: CART with Gini impurity, bootstrap samples, out-of-bag scores, trees grown in
// parallel. Compiled into emonav::emonav; evaluation is header-only (impl/random_forest.hpp).
#include "emonav/perception/random_forest.hpp"

#include "emonav/core/detail/splitmix64.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>
#include <utility>

namespace emonav::perception {
namespace {

/// splitmix64: a small, portable generator (the streams must not depend on the standard library).
struct Rng {
    std::uint64_t state;
    std::uint64_t next() { return core::detail::splitmix64_next(state); }
    /// Uniform in [0, n) (multiply-shift; the bias is below 2^-32 for the sizes used here).
    std::uint32_t below(std::uint32_t n) {
        return static_cast<std::uint32_t>(((next() >> 32) * static_cast<std::uint64_t>(n)) >> 32);
    }
};

std::uint64_t tree_seed(std::uint64_t seed, std::size_t tree) {
    Rng r{seed ^ (0xD1B54A32D192ED03ULL * (static_cast<std::uint64_t>(tree) + 1))};
    r.next();
    return r.next();
}

struct Item {
    float value;
    std::uint32_t row;
};

struct Task {
    std::uint32_t node, begin, end;
    int depth;
};

/// Grows one tree. Scratch buffers are per builder (one per thread).
class TreeBuilder {
public:
    TreeBuilder(const TrainingSet& data, const ForestParams& params, const std::vector<int>& active, int mtry,
                const double class_weight[2])
        : d_(data), p_(params), active_(active), mtry_(mtry), cw_{class_weight[0], class_weight[1]} {}

    void build(std::size_t tree, std::vector<RandomForest::Node>& out, std::vector<std::uint8_t>& inbag) {
        const std::size_t n = d_.rows();
        Rng rng{tree_seed(p_.seed, tree)};
        weight_.assign(n, 0.0);
        inbag.assign(n, 0);
        if (p_.bootstrap) {
            for (std::size_t k = 0; k < n; ++k) weight_[rng.below(static_cast<std::uint32_t>(n))] += 1.0;
        } else {
            std::fill(weight_.begin(), weight_.end(), 1.0);
        }
        rows_.clear();
        for (std::size_t i = 0; i < n; ++i) {
            if (weight_[i] > 0.0) {
                inbag[i] = 1;
                weight_[i] *= cw_[d_.y[i]];
                rows_.push_back(static_cast<std::uint32_t>(i));
            }
        }
        perm_ = active_;
        items_.resize(rows_.size());
        out.clear();
        out.emplace_back();
        stack_.clear();
        stack_.push_back({0, 0, static_cast<std::uint32_t>(rows_.size()), 0});
        while (!stack_.empty()) {
            const Task t = stack_.back();
            stack_.pop_back();
            split_node(t, out, rng);
        }
    }

private:
    void split_node(const Task& t, std::vector<RandomForest::Node>& out, Rng& rng) {
        double a0 = 0.0, a1 = 0.0;
        for (std::uint32_t k = t.begin; k < t.end; ++k) {
            const std::uint32_t r = rows_[k];
            (d_.y[r] ? a1 : a0) += weight_[r];
        }
        const std::uint32_t count = t.end - t.begin;
        const float leaf_value = static_cast<float>(a1 / (a0 + a1));
        if (t.depth >= p_.max_depth || count < static_cast<std::uint32_t>(p_.min_samples_split) || a0 <= 0.0 ||
            a1 <= 0.0) {
            out[t.node] = {-1, leaf_value, 0};
            return;
        }
        const std::uint32_t min_leaf = static_cast<std::uint32_t>(p_.min_samples_leaf);
        double best_score = -1.0;
        int best_feature = -1;
        float best_threshold = 0.0f;
        int tried = 0;
        const std::size_t nf = perm_.size();
        for (std::size_t j = 0; j < nf && tried < mtry_; ++j) {
            // Partial Fisher-Yates: draw the next feature among the untried ones.
            const std::size_t pick = j + rng.below(static_cast<std::uint32_t>(nf - j));
            std::swap(perm_[j], perm_[pick]);
            const int f = perm_[j];
            for (std::uint32_t k = t.begin; k < t.end; ++k) {
                const std::uint32_t r = rows_[k];
                items_[k] = {d_.x[static_cast<std::size_t>(r) * d_.dims + static_cast<std::size_t>(f)], r};
            }
            auto first = items_.begin() + t.begin;
            auto last = items_.begin() + t.end;
            std::sort(first, last, [](const Item& x, const Item& y) {
                return x.value < y.value || (x.value == y.value && x.row < y.row);
            });
            if (!(items_[t.begin].value < items_[t.end - 1].value)) continue;  // constant: does not count
            ++tried;
            double l0 = 0.0, l1 = 0.0;
            for (std::uint32_t k = t.begin; k + 1 < t.end; ++k) {
                const std::uint32_t r = items_[k].row;
                (d_.y[r] ? l1 : l0) += weight_[r];
                const float v = items_[k].value;
                const float vn = items_[k + 1].value;
                if (!(v < vn)) continue;
                const std::uint32_t nl = k + 1 - t.begin;
                if (nl < min_leaf || count - nl < min_leaf) continue;
                const double wl = l0 + l1, r0 = a0 - l0, r1 = a1 - l1, wr = r0 + r1;
                if (wl <= 0.0 || wr <= 0.0) continue;
                const double score = (l0 * l0 + l1 * l1) / wl + (r0 * r0 + r1 * r1) / wr;
                if (score > best_score) {
                    best_score = score;
                    best_feature = f;
                    float mid = v + (vn - v) * 0.5f;
                    if (!(mid < vn) || !(mid >= v)) mid = v;
                    best_threshold = mid;
                }
            }
        }
        if (best_feature < 0) {
            out[t.node] = {-1, leaf_value, 0};
            return;
        }
        const std::size_t f = static_cast<std::size_t>(best_feature);
        auto mid = std::stable_partition(rows_.begin() + t.begin, rows_.begin() + t.end, [&](std::uint32_t r) {
            return d_.x[static_cast<std::size_t>(r) * d_.dims + f] <= best_threshold;
        });
        const auto split = static_cast<std::uint32_t>(mid - rows_.begin());
        const auto left = static_cast<std::uint32_t>(out.size());
        out[t.node] = {best_feature, best_threshold, left};
        out.emplace_back();
        out.emplace_back();
        stack_.push_back({left + 1, split, t.end, t.depth + 1});
        stack_.push_back({left, t.begin, split, t.depth + 1});
    }

    const TrainingSet& d_;
    const ForestParams& p_;
    const std::vector<int>& active_;
    int mtry_;
    double cw_[2];
    std::vector<double> weight_;
    std::vector<std::uint32_t> rows_;
    std::vector<int> perm_;
    std::vector<Item> items_;
    std::vector<Task> stack_;
};

}  // namespace

RandomForest RandomForest::train(const TrainingSet& data, const ForestParams& params, OutOfBag* oob) {
    return train(data, params, oob, {});
}

RandomForest RandomForest::train(const TrainingSet& data, const ForestParams& params, OutOfBag* oob,
                                 const std::function<void(std::size_t, std::size_t)>& on_tree) {
    params.validate();
    constexpr std::string_view s = "RandomForest::train";
    require(data.dims >= 1, s, "dims", data.dims, "must be >= 1");
    require(data.rows() >= 2, s, "rows", data.rows(), "need at least 2 samples");
    require(data.x.size() == data.rows() * data.dims, s, "x.size()", data.x.size(), "must be rows * dims");
    require(data.rows() < (1ULL << 31), s, "rows", data.rows(), "too many samples");
    require(data.dims <= 255, s, "dims", data.dims, "at most 255 features");
    std::size_t positives = 0;
    for (std::size_t i = 0; i < data.rows(); ++i) {
        require(data.y[i] <= 1, s, "y", static_cast<int>(data.y[i]), "labels must be 0 or 1");
        positives += data.y[i];
    }
    require(positives > 0 && positives < data.rows(), s, "positives", positives, "need samples of both classes");
    for (std::size_t i = 0; i < data.x.size(); ++i)
        if (!std::isfinite(data.x[i]))
            throw field_error(s, "x", data.x[i],
                              "non-finite feature in row " + std::to_string(i / data.dims) + ", column " +
                                  std::to_string(i % data.dims));
    std::vector<int> active = params.active_features;
    if (active.empty())
        for (std::size_t f = 0; f < data.dims; ++f) active.push_back(static_cast<int>(f));
    for (int f : active) require(static_cast<std::size_t>(f) < data.dims, s, "active_features", f, "exceeds dims - 1");
    std::sort(active.begin(), active.end());
    active.erase(std::unique(active.begin(), active.end()), active.end());
    int mtry = params.features_per_split;
    if (mtry == 0) mtry = std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(active.size())))));
    mtry = std::min<int>(mtry, static_cast<int>(active.size()));

    double cw[2] = {1.0, 1.0};
    if (params.balance == ClassBalance::weighted) {
        const double n = static_cast<double>(data.rows());
        cw[1] = n / (2.0 * static_cast<double>(positives));
        cw[0] = n / (2.0 * static_cast<double>(data.rows() - positives));
    }

    const std::size_t T = static_cast<std::size_t>(params.trees);
    std::vector<std::vector<Node>> trees(T);
    const bool want_oob = oob != nullptr && params.out_of_bag && params.bootstrap;
    std::vector<std::vector<std::uint8_t>> inbag(want_oob ? T : 0);
    std::atomic<std::size_t> next{0};
    std::mutex progress_mutex;
    std::size_t trees_done = 0;
    auto worker = [&]() {
        TreeBuilder builder(data, params, active, mtry, cw);
        std::vector<std::uint8_t> local_inbag;
        for (std::size_t t = next++; t < T; t = next++) {
            builder.build(t, trees[t], local_inbag);
            if (want_oob) inbag[t] = local_inbag;
            if (on_tree) {
                const std::lock_guard<std::mutex> lock(progress_mutex);
                on_tree(++trees_done, T);
            }
        }
    };
    const std::size_t nthreads = std::min<std::size_t>(static_cast<std::size_t>(params.threads), T);
    if (nthreads <= 1) {
        worker();
    } else {
        std::vector<std::thread> pool;
        for (std::size_t i = 0; i < nthreads; ++i) pool.emplace_back(worker);
        for (auto& th : pool) th.join();
    }

    RandomForest forest;
    forest.inputs_ = data.dims;
    std::size_t total = 0;
    for (const auto& t : trees) total += t.size();
    forest.nodes_.reserve(total);
    for (const auto& t : trees) {
        require(t.size() < (1u << 24), s, "tree nodes", t.size(), "a tree exceeds 2^24 nodes; limit max_depth");
        const auto offset = static_cast<std::uint32_t>(forest.nodes_.size());
        forest.roots_.push_back(offset);
        for (Node node : t) {
            if (node.feature >= 0) node.left += offset;
            forest.nodes_.push_back(node);
        }
    }
    forest.build_walk();

    if (oob) {
        *oob = OutOfBag{};
        oob->probability.assign(data.rows(), std::numeric_limits<float>::quiet_NaN());
        if (want_oob) {
            std::size_t correct = 0;
            for (std::size_t i = 0; i < data.rows(); ++i) {
                double sum = 0.0;
                int votes = 0;
                for (std::size_t t = 0; t < T; ++t) {
                    if (inbag[t][i]) continue;
                    sum += detail::walk(forest.nodes_.data(), forest.roots_[t], data.row(i));
                    ++votes;
                }
                if (votes == 0) continue;
                const float p = static_cast<float>(sum / votes);
                oob->probability[i] = p;
                ++oob->scored;
                correct += ((p > 0.5f) == (data.y[i] == 1)) ? 1 : 0;
            }
            oob->accuracy = oob->scored ? static_cast<double>(correct) / static_cast<double>(oob->scored) : 0.0;
        }
    }
    return forest;
}

}  // namespace emonav::perception
