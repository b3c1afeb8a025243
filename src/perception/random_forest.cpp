// Random forest: CART/Gini training, flat inference, emonav_forest v1 text format.
#include "emonav/core/detail/regular_file.hpp"
#include "emonav/perception/random_forest.hpp"

#include "emonav/core/detail/parse_number.hpp"
#include "emonav/core/detail/splitmix64.hpp"

#include <cerrno>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <limits>
#include <mutex>
#include <ostream>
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

float walk(const RandomForest::Node* nodes, std::uint32_t i, const float* x) {
    while (nodes[i].feature >= 0) i = nodes[i].left + (x[nodes[i].feature] > nodes[i].value ? 1u : 0u);
    return nodes[i].value;
}

// ---- file format parsing
constexpr std::string_view kMagic = "emonav_forest";
constexpr int kVersion = 2;  // 2 added the decision threshold line; version 1 files still load (threshold 0.5)
constexpr std::size_t kMaxNodes = 50'000'000;

class LineReader {
public:
    LineReader(std::istream& in, std::string_view name) : in_(in), name_(name) {}
    /// The next line split into whitespace tokens; throws on end of file (truncation).
    const std::vector<std::string_view>& next(std::string_view expecting) {
        if (!std::getline(in_, line_))
            throw Error(std::string(name_) + ":" + std::to_string(line_no_ + 1) + ": truncated model file, expected " +
                        std::string(expecting));
        ++line_no_;
        if (!line_.empty() && line_.back() == '\r') line_.pop_back();
        tokens_.clear();
        std::string_view s(line_);
        std::size_t i = 0;
        while (i < s.size()) {
            while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
            if (i >= s.size()) break;
            std::size_t j = i;
            while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
            tokens_.push_back(s.substr(i, j - i));
            i = j;
        }
        return tokens_;
    }
    const std::string& line() const { return line_; }
    std::string at() const { return std::string(name_) + ":" + std::to_string(line_no_); }

private:
    std::istream& in_;
    std::string_view name_;
    std::string line_;
    std::vector<std::string_view> tokens_;
    std::size_t line_no_ = 0;
};

template <typename T>
T parse_int(std::string_view t, const std::string& at, std::string_view field) {
    return core::detail::parse_number_or_throw<T>(t, at, field);
}

// strtof, not from_chars: the file stores exact hexadecimal floats ("%a"). A value beyond the float range
// is an error with that reason; one below the smallest normal float keeps its (denormal or zero) value.
float parse_float(std::string_view t, const std::string& at, std::string_view field) {
    using core::detail::NumberParse;
    const std::string s(t);
    errno = 0;
    char* end = nullptr;
    const float v = std::strtof(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size())
        throw field_error(at, field, t, core::detail::number_parse_reason<float>(NumberParse::malformed));
    if (errno == ERANGE && std::isinf(v))
        throw field_error(at, field, t, core::detail::number_parse_reason<float>(NumberParse::out_of_range));
    return v;
}

double parse_double(std::string_view t, const std::string& at, std::string_view field) {
    const std::string s(t);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size()) throw field_error(at, field, t, "not a number");
    return v;
}

}  // namespace

void ForestParams::validate() const {
    constexpr std::string_view s = "ForestParams";
    require(trees >= 1, s, "trees", trees, "must be >= 1");
    require(max_depth >= 1 && max_depth <= 64, s, "max_depth", max_depth, "must be in [1, 64]");
    require(min_samples_split >= 2, s, "min_samples_split", min_samples_split, "must be >= 2");
    require(min_samples_leaf >= 1, s, "min_samples_leaf", min_samples_leaf, "must be >= 1");
    require(features_per_split >= 0, s, "features_per_split", features_per_split, "must be >= 0");
    require(threads >= 1, s, "threads", threads, "must be >= 1");
    for (int f : active_features) require(f >= 0, s, "active_features", f, "must be >= 0");
}

void RandomForest::set_decision_threshold(double threshold) {
    require(threshold >= 0.0 && threshold <= 1.0, "RandomForest", "decision_threshold", threshold, "must lie in [0, 1]");
    decision_threshold_ = threshold;
}

void RandomForest::set_description(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    description_ = std::move(text);
}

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
    for (int f : active)
        require(static_cast<std::size_t>(f) < data.dims, s, "active_features", f, "exceeds dims - 1");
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
                    sum += walk(forest.nodes_.data(), forest.roots_[t], data.row(i));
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

void RandomForest::build_walk() {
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

float RandomForest::predict(const float* x) const {
    float sum = 0.0f;
    const WalkNode* w = walk_.data();
    for (std::size_t t = 0; t < roots_.size(); ++t) {
        std::uint32_t i = roots_[t];
        while (w[i].link >> 8) i = step(w, i, x);
        sum += w[i].threshold;  // a leaf keeps its value there
    }
    return sum / static_cast<float>(roots_.size());
}

void RandomForest::predict_batch(const float* x, std::size_t rows, std::size_t stride, float* out) const {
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

float RandomForest::vote_fraction(const float* x) const {
    std::size_t votes = 0;
    for (std::uint32_t r : roots_) votes += walk(nodes_.data(), r, x) > 0.5f ? 1 : 0;
    return static_cast<float>(votes) / static_cast<float>(roots_.size());
}

void RandomForest::save(std::ostream& out) const {
    require(!empty(), "RandomForest::save", "trees", roots_.size(), "cannot save an empty forest");
    out << kMagic << ' ' << kVersion << '\n';
    out << "inputs " << inputs_ << '\n';
    out << "description " << description_ << '\n';
    char buf[96];
    std::snprintf(buf, sizeof buf, "threshold %a\n", decision_threshold_);
    out << buf;
    out << "trees " << roots_.size() << '\n';
    for (std::size_t t = 0; t < roots_.size(); ++t) {
        const std::uint32_t begin = roots_[t];
        const std::uint32_t end = t + 1 < roots_.size() ? roots_[t + 1] : static_cast<std::uint32_t>(nodes_.size());
        out << "tree " << t << ' ' << (end - begin) << '\n';
        for (std::uint32_t i = begin; i < end; ++i) {
            const Node& n = nodes_[i];
            std::snprintf(buf, sizeof buf, "%d %a %u\n", n.feature, static_cast<double>(n.value),
                          n.feature >= 0 ? n.left - begin : 0u);
            out << buf;
        }
    }
    out << "end\n";
}

void RandomForest::save(const std::string& path) const {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw Error(path + ": cannot open for writing");
    save(out);
    out.flush();
    if (!out) throw Error(path + ": write failed");
}

RandomForest RandomForest::load(std::istream& in, std::string_view name, std::size_t expected_inputs) {
    LineReader lr(in, name);
    RandomForest f;
    int version = 0;
    {
        const auto& t = lr.next("the header 'emonav_forest 2'");
        if (t.size() != 2 || t[0] != kMagic) throw field_error(lr.at(), "magic", lr.line(), "not an emonav forest file");
        version = parse_int<int>(t[1], lr.at(), "version");
        require(version == 1 || version == kVersion, lr.at(), "version", version,
                "unsupported (this build reads versions 1 and 2)");
    }
    {
        const auto& t = lr.next("'inputs N'");
        if (t.size() != 2 || t[0] != "inputs") throw field_error(lr.at(), "inputs", lr.line(), "expected 'inputs N'");
        f.inputs_ = parse_int<std::size_t>(t[1], lr.at(), "inputs");
        require(f.inputs_ >= 1 && f.inputs_ <= 255, lr.at(), "inputs", f.inputs_, "must be in [1, 255]");
        if (expected_inputs != 0)
            require(f.inputs_ == expected_inputs, lr.at(), "inputs", f.inputs_,
                    "does not match the expected feature count " + std::to_string(expected_inputs));
    }
    {
        lr.next("'description ...'");
        const std::string& line = lr.line();
        if (line.rfind("description", 0) != 0) throw field_error(lr.at(), "description", line, "expected 'description ...'");
        f.description_ = line.size() > 12 ? line.substr(12) : std::string();
    }
    if (version >= 2) {
        const auto& t = lr.next("'threshold T'");
        if (t.size() != 2 || t[0] != "threshold") throw field_error(lr.at(), "threshold", lr.line(), "expected 'threshold T'");
        const double v = parse_double(t[1], lr.at(), "threshold");
        require(v >= 0.0 && v <= 1.0, lr.at(), "threshold", v, "must lie in [0, 1]");
        f.decision_threshold_ = v;
    }
    std::size_t tree_count = 0;
    {
        const auto& t = lr.next("'trees N'");
        if (t.size() != 2 || t[0] != "trees") throw field_error(lr.at(), "trees", lr.line(), "expected 'trees N'");
        tree_count = parse_int<std::size_t>(t[1], lr.at(), "trees");
        require(tree_count >= 1 && tree_count <= 100000, lr.at(), "trees", tree_count, "must be in [1, 100000]");
    }
    for (std::size_t k = 0; k < tree_count; ++k) {
        const auto& t = lr.next("'tree " + std::to_string(k) + " NODES'");
        if (t.size() != 3 || t[0] != "tree") throw field_error(lr.at(), "tree", lr.line(), "expected 'tree INDEX NODES'");
        const auto index = parse_int<std::size_t>(t[1], lr.at(), "tree index");
        require(index == k, lr.at(), "tree index", index, "expected " + std::to_string(k));
        const auto count = parse_int<std::size_t>(t[2], lr.at(), "node count");
        require(count >= 1 && count < (1u << 24) && f.nodes_.size() + count <= kMaxNodes, lr.at(), "node count",
                count, "must be in [1, 2^24) and the forest at most 5e7 nodes");
        const auto begin = static_cast<std::uint32_t>(f.nodes_.size());
        f.roots_.push_back(begin);
        std::vector<std::uint8_t> referenced(count, 0);
        for (std::size_t i = 0; i < count; ++i) {
            const auto& nt = lr.next("a node line 'FEATURE VALUE LEFT'");
            if (nt.size() != 3) throw field_error(lr.at(), "node", lr.line(), "expected 'FEATURE VALUE LEFT'");
            Node node;
            node.feature = parse_int<std::int32_t>(nt[0], lr.at(), "feature");
            node.value = parse_float(nt[1], lr.at(), "value");
            const auto left = parse_int<std::uint32_t>(nt[2], lr.at(), "left");
            if (node.feature >= 0) {
                require(static_cast<std::size_t>(node.feature) < f.inputs_, lr.at(), "feature", node.feature,
                        "exceeds inputs - 1");
                require(std::isfinite(node.value), lr.at(), "threshold", node.value, "must be finite");
                require(left > i && static_cast<std::size_t>(left) + 1 < count, lr.at(), "left", left,
                        "child index must follow its parent within the tree");
                require(!referenced[left] && !referenced[left + 1], lr.at(), "left", left,
                        "child already has a parent");
                referenced[left] = referenced[left + 1] = 1;
                node.left = begin + left;
            } else {
                require(node.feature == -1, lr.at(), "feature", node.feature, "must be -1 for a leaf or >= 0");
                require(node.value >= 0.0f && node.value <= 1.0f, lr.at(), "leaf value", node.value,
                        "must lie in [0, 1]");
                node.left = 0;
            }
            f.nodes_.push_back(node);
        }
    }
    {
        const auto& t = lr.next("'end'");
        if (t.size() != 1 || t[0] != "end") throw field_error(lr.at(), "end", lr.line(), "expected 'end'");
    }
    f.build_walk();
    return f;
}

RandomForest RandomForest::load(const std::string& path, std::size_t expected_inputs) {
    core::detail::require_regular_file_or_absent(path, path, "file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open model file");
    return load(in, path, expected_inputs);
}

}  // namespace emonav::perception
