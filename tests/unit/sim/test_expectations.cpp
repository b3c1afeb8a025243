// The expect: block checker: strict keys and values, and each expectation evaluated against a run's
// result (synthetic results with known numbers).
#include <catch2/catch.hpp>

#include <limits>
#include <map>
#include <string>

#include "emonav/sim/scenario.hpp"
#include "emonav_harness/expectations.hpp"

using namespace emonav;
using sim::ExpectationVerdict;
using sim::ScenarioExpectations;

namespace {

std::string error_of(const std::map<std::string, std::string>& entries) {
    try {
        ScenarioExpectations::parse(entries, "s.yaml");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

sim::RunResult result(const std::string& name, bool reached, double path, double max_sii, double center) {
    sim::RunResult r;
    r.name = name;
    r.reached_goal = reached;
    r.world_collisions = 1;
    r.metrics.collisions = 0;
    r.metrics.path_length_m = path;
    r.metrics.max_sii_true = max_sii;
    r.metrics.min_center_distance_m = center;
    r.metrics.min_surface_distance_m = center - 0.55;
    r.metrics.time_to_goal_s = reached ? 12.5 : std::numeric_limits<double>::quiet_NaN();
    return r;
}

ExpectationVerdict verdict(const sim::ExpectationReport& rep, const std::string& key) {
    for (const auto& o : rep.outcomes)
        if (o.key == key) return o.verdict;
    FAIL("no outcome for " << key);
    return ExpectationVerdict::failed;
}

}  // namespace

TEST_CASE("expectations: unknown keys and bad values name the file, the key and the value") {
    CHECK_THAT(error_of({{"reached_gaol", "true"}}),
               Catch::Contains("s.yaml: expect.reached_gaol = 'reached_gaol': unknown key (allowed: max_collisions,"));
    CHECK_THAT(error_of({{"min_distance_above", "0.6"}}), Catch::Contains("renamed to min_center_distance_above"));
    CHECK_THAT(error_of({{"reached_goal", "yes"}}),
               Catch::Contains("expect.reached_goal = 'yes': must be true or false"));
    CHECK_THAT(error_of({{"max_collisions", "-1"}}),
               Catch::Contains("expect.max_collisions = '-1': must be an integer >= 0"));
    CHECK_THAT(error_of({{"max_collisions", "1.5"}}), Catch::Contains("expect.max_collisions"));
    CHECK_THAT(error_of({{"max_sii_below", "1.5"}}),
               Catch::Contains("expect.max_sii_below = '1.5': must be in [0, 1]"));
    CHECK_THAT(error_of({{"max_sii_below", "low"}}), Catch::Contains("not a number"));
    CHECK_THAT(error_of({{"min_center_distance_above", "1e999"}}),
               Catch::Contains("outside the range of a 64-bit double"));
    CHECK_THAT(error_of({{"max_time_to_goal_s", "0"}}), Catch::Contains("expect.max_time_to_goal_s"));
    CHECK_THAT(error_of({{"shorter_than", "a b"}}), Catch::Contains("expect.shorter_than = 'a b'"));
    CHECK(error_of({{"reached_goal", "true"}, {"max_sii_below", "0.14"}, {"shorter_than", "other"}}).empty());
}

TEST_CASE("expectations: read from the scenario file; the library's loader only checks the block's shape") {
    const std::string yaml = "name: s\nworld: {bounds: [0, 0, 6, 4]}\nrobot: {start: [1, 2, 0], goal: [5, 2]}\n";
    // The harness reads the block from the scenario text and refuses bad keys and values, naming the file.
    CHECK_THROWS_WITH(sim::parse_expectations(yaml + "expect: {reached_gaol: true}\n", "s.yaml"),
                      Catch::Contains("s.yaml: expect.reached_gaol = 'reached_gaol': unknown key (allowed:"));
    CHECK_THROWS_WITH(sim::parse_expectations(yaml + "expect: {max_sii_below: 1.5}\n", "s.yaml"),
                      Catch::Contains("s.yaml: expect.max_sii_below = '1.5': must be in [0, 1]"));
    const auto e = sim::parse_expectations(yaml + "expect: {reached_goal: true, max_sii_below: 0.14}\n", "s.yaml");
    CHECK(e.size() == 2);
    CHECK(sim::parse_expectations(yaml, "s.yaml").empty());
    CHECK_THROWS_WITH(sim::parse_expectations("name: [", "s.yaml"), Catch::Contains("s.yaml: malformed YAML"));
    // The library's loader accepts any well-shaped block and keeps nothing of it ...
    CHECK_NOTHROW(sim::parse_scenario(yaml + "expect: {reached_gaol: true}\n", "s.yaml"));
    CHECK_NOTHROW(sim::parse_scenario(yaml + "expect: {reached_goal: true}\n", "s.yaml"));
    // ... and both refuse a block of the wrong shape, naming the file and the field.
    for (const std::string bad : {"expect: [reached_goal]\n", "expect: {reached_goal: [true]}\n"}) {
        INFO(bad);
        const char* field = bad[8] == '[' ? "s.yaml: expect = " : "s.yaml: expect.reached_goal = ";
        CHECK_THROWS_WITH(sim::parse_scenario(yaml + bad, "s.yaml"), Catch::Contains(field));
        CHECK_THROWS_WITH(sim::parse_expectations(yaml + bad, "s.yaml"), Catch::Contains(field));
    }
    // From a file: the same checker, the file named in errors.
    const std::string missing = "no_such_scenario_file.yaml";
    CHECK_THROWS_WITH(sim::load_expectations(missing), Catch::Contains(missing + ": cannot open scenario file"));
}

TEST_CASE("expectations: each key is evaluated against the result") {
    const auto e = ScenarioExpectations::parse({{"reached_goal", "true"},
                                                {"max_collisions", "0"},
                                                {"max_person_collisions", "0"},
                                                {"max_sii_below", "0.14"},
                                                {"max_sii_above", "0.10"},
                                                {"min_center_distance_above", "1.0"},
                                                {"min_surface_distance_above", "0.5"},
                                                {"max_time_to_goal_s", "12.5"},
                                                {"shorter_than", "longer"}},
                                               "s.yaml");
    CHECK(e.references() == std::vector<std::string>{"longer"});
    const sim::RunResult r = result("s", true, 6.0, 0.12, 1.2);
    const sim::RunResult longer = result("longer", true, 6.5, 0.0, 2.0);
    const auto rep = e.check(r, [&](const std::string& name) { return name == "longer" ? &longer : nullptr; });
    REQUIRE(rep.outcomes.size() == 9);
    CHECK(verdict(rep, "reached_goal") == ExpectationVerdict::passed);
    CHECK(verdict(rep, "max_collisions") == ExpectationVerdict::failed);  // 1 world collision
    CHECK(verdict(rep, "max_person_collisions") == ExpectationVerdict::passed);
    CHECK(verdict(rep, "max_sii_below") == ExpectationVerdict::passed);
    CHECK(verdict(rep, "max_sii_above") == ExpectationVerdict::passed);
    CHECK(verdict(rep, "min_center_distance_above") == ExpectationVerdict::passed);
    CHECK(verdict(rep, "min_surface_distance_above") == ExpectationVerdict::passed);  // 0.65 > 0.5
    CHECK(verdict(rep, "max_time_to_goal_s") == ExpectationVerdict::passed);          // 12.5 <= 12.5
    CHECK(verdict(rep, "shorter_than") == ExpectationVerdict::passed);
    CHECK(rep.failures() == 1);
    CHECK(rep.describe() == "max_collisions 0: got 1");
    // The other way round, and without the referenced scenario.
    const sim::RunResult worse = result("s", false, 7.0, 0.2, 0.9);
    const auto bad = e.check(worse, [&](const std::string&) -> const sim::RunResult* { return nullptr; });
    CHECK(verdict(bad, "reached_goal") == ExpectationVerdict::failed);
    CHECK(verdict(bad, "max_sii_below") == ExpectationVerdict::failed);
    CHECK(verdict(bad, "min_center_distance_above") == ExpectationVerdict::failed);
    CHECK(verdict(bad, "max_time_to_goal_s") == ExpectationVerdict::failed);
    CHECK(verdict(bad, "shorter_than") == ExpectationVerdict::skipped);
    CHECK_THAT(bad.describe(ExpectationVerdict::skipped), Catch::Contains("'longer' is not in this run"));
    CHECK_THAT(bad.describe(), Catch::Contains("max_time_to_goal_s 12.5: got goal not reached"));
    // No people: the minimum distance is infinite and passes a lower bound.
    const auto none = ScenarioExpectations::parse({{"min_center_distance_above", "3"}}, "s.yaml")
                          .check(result("s", true, 4.0, 0.0, std::numeric_limits<double>::infinity()));
    CHECK(none.failures() == 0);
    CHECK(ScenarioExpectations::parse({}, "s.yaml").empty());
}
