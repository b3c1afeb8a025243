// Random forest model files (the emonav_forest text format, version 2; version 1 still loads): save and
// load with every field checked. Compiled into emonav::io.
#include "emonav/core/detail/regular_file.hpp"
#include "emonav/perception/random_forest.hpp"

#include "emonav/core/detail/parse_number.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <limits>
#include <ostream>
#include <utility>

namespace emonav::perception {
namespace {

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
        if (t.size() != 2 || t[0] != kMagic)
            throw field_error(lr.at(), "magic", lr.line(), "not an emonav forest file");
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
        if (line.rfind("description", 0) != 0)
            throw field_error(lr.at(), "description", line, "expected 'description ...'");
        f.description_ = line.size() > 12 ? line.substr(12) : std::string();
    }
    if (version >= 2) {
        const auto& t = lr.next("'threshold T'");
        if (t.size() != 2 || t[0] != "threshold")
            throw field_error(lr.at(), "threshold", lr.line(), "expected 'threshold T'");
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
        if (t.size() != 3 || t[0] != "tree")
            throw field_error(lr.at(), "tree", lr.line(), "expected 'tree INDEX NODES'");
        const auto index = parse_int<std::size_t>(t[1], lr.at(), "tree index");
        require(index == k, lr.at(), "tree index", index, "expected " + std::to_string(k));
        const auto count = parse_int<std::size_t>(t[2], lr.at(), "node count");
        require(count >= 1 && count < (1u << 24) && f.nodes_.size() + count <= kMaxNodes, lr.at(), "node count", count,
                "must be in [1, 2^24) and the forest at most 5e7 nodes");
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