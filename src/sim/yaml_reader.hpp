#pragma once
// Strict YAML reading shared by the scenario and study loaders (internal to emonav::sim): every error is
// an emonav::Error "<source>: <key path> = <value>: <reason>".

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <set>
#include <string>
#include <vector>

namespace emonav::sim::detail {

class YamlReader {
public:
    /// `source` names the file (or "<string>") in every error.
    explicit YamlReader(std::string source) : src_(std::move(source)) {}

    /// Throws field_error(source, key, value, reason).
    [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& reason) const;
    /// Requires `n` to be a mapping whose keys are plain, unique names from `allowed`; `where` is its path.
    void keys(const YAML::Node& n, const std::string& where, const std::set<std::string>& allowed) const;
    /// "a.b", or b when a is empty.
    static std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }
    /// The node as text for messages (its scalar, or its YAML).
    static std::string text(const YAML::Node& n);

    double number(const YAML::Node& n, const std::string& key) const;  ///< a finite number
    /// A finite number in [lo, hi]; `range` spells the interval for the message.
    double number_in(const YAML::Node& n, const std::string& key, double lo, double hi, const char* range) const;
    bool boolean(const YAML::Node& n, const std::string& key) const;
    std::string string(const YAML::Node& n, const std::string& key) const;  ///< a scalar
    /// A list of lo..hi finite numbers.
    std::vector<double> numbers(const YAML::Node& n, const std::string& key, std::size_t lo, std::size_t hi) const;

    const std::string& source() const { return src_; }

private:
    std::string src_;
};

}  // namespace emonav::sim::detail
