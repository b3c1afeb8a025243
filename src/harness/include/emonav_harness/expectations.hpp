#pragma once
/// \file
/// The expected outcomes a scenario file declares under `expect:` (docs/scenarios.md), as a checker of its
/// own: read from the scenario file (load_expectations; the library's scenario loader does not keep the
/// block), parsed and validated strictly (an unknown key or a bad value is an error naming the file, the
/// key and the value), then evaluated against a run's result, reporting each expectation as passed,
/// failed or skipped. `emonav sim` reads them when it loads each scenario, checks them after each run and
/// exits with status 2 when one fails; the tests run the shipped scenarios through the same checker.
///
/// Keys (all optional):
///
/// | key | value | holds when |
/// |---|---|---|
/// | `reached_goal` | true / false | RunResult::reached_goal equals it |
/// | `max_collisions` | integer >= 0 | robot contact onsets with anything (Box2D) <= it |
/// | `max_person_collisions` | integer >= 0 | metric surface contacts with people <= it |
/// | `max_robot_caused_contacts` | integer >= 0 | contacts the robot caused (moving towards the other body) <= it |
/// | `max_sii_below` | number in [0, 1] | the episode's max SII (true zones) < it |
/// | `max_sii_above` | number in [0, 1] | the episode's max SII (true zones) > it |
/// | `min_center_distance_above` | number >= 0 [m] | the minimum robot-person centre distance > it |
/// | `min_surface_distance_above` | number [m] | the minimum robot-person surface distance > it |
/// | `max_time_to_goal_s` | number > 0 [s] | the goal is reached no later than it |
/// | `shorter_than` | a scenario name | the path is shorter than that scenario's in this run (skipped if not run) |

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "emonav/sim/runner.hpp"

namespace emonav::sim {

/// How one expectation came out.
enum class ExpectationVerdict : std::uint8_t {
    passed,
    failed,
    skipped,  ///< could not be evaluated (shorter_than a scenario that is not in the run)
};

/// One evaluated expectation.
struct ExpectationOutcome {
    std::string key;       ///< e.g. "max_sii_below"
    std::string expected;  ///< the value the file gives, e.g. "0.14"
    std::string actual;    ///< what the run gave, e.g. "0.2031"
    ExpectationVerdict verdict = ExpectationVerdict::passed;
    std::string note;  ///< why it was skipped, or what it compared with
};

/// Every outcome of one scenario's expectations.
struct ExpectationReport {
    std::string scenario;                      ///< the scenario's name
    std::vector<ExpectationOutcome> outcomes;  ///< in key order
    /// Number of failed expectations.
    int failures() const;
    /// "max_sii_below 0.14: got 0.2031" lines, one per failed (or skipped) expectation, joined by "; ".
    std::string describe(ExpectationVerdict which = ExpectationVerdict::failed) const;
};

/// The validated `expect:` block of one scenario. Immutable; cheap to copy.
class ScenarioExpectations {
public:
    /// Every key `expect:` accepts, sorted.
    static const std::vector<std::string>& keys();
    /// Validates the block's entries (key -> scalar text). Throws emonav::Error
    /// "<source>: expect.<key> = '<value>': <reason>" on an unknown key or a value of the wrong kind.
    static ScenarioExpectations parse(const std::map<std::string, std::string>& entries, const std::string& source);

    /// True when the block declares nothing.
    bool empty() const { return entries_.empty(); }
    /// Number of expectations the block declares.
    std::size_t size() const { return entries_.size(); }
    /// The scenario names this block compares with (shorter_than), possibly empty.
    std::vector<std::string> references() const;
    /// Evaluates every expectation against `result`. `other` returns the result of another scenario of the
    /// same run by name, or nullptr when it is not in the run (its expectations are then skipped).
    ExpectationReport check(const RunResult& result,
                            const std::function<const RunResult*(const std::string&)>& other = {}) const;

private:
    std::map<std::string, std::string> entries_;
};

/// The validated `expect:` block of the scenario file at `path` (empty when the file has none). Throws
/// emonav::Error naming the file on an unreadable file or malformed YAML, "<path>: expect = ...: must be a
/// mapping of name: value" or "<path>: expect.<key> = ...: must be a scalar" on a block of the wrong shape,
/// and as ScenarioExpectations::parse on an unknown key or a bad value. Only the `expect:` block is read:
/// the rest of the file is sim::load_scenario's.
ScenarioExpectations load_expectations(const std::string& path);
/// The validated `expect:` block of scenario YAML text; `source` names it in error messages.
ScenarioExpectations parse_expectations(std::string_view yaml_text, const std::string& source = "<string>");

}  // namespace emonav::sim
