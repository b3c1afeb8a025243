// Downstream use of emonav::sim through find_package(emonav): parse a small scenario and run the loop.
#include <emonav/emonav.hpp>
#include <emonav/sim.hpp>

#include <iostream>

int main() {
    namespace en = emonav;
    const char* yaml = R"(
name: consumer_pass
duration: 30
world: {bounds: [0, 0, 6, 4]}
robot: {start: [1.0, 2.0, 0.0], goal: [5.0, 2.0]}
people:
  - {id: 1, emotion: angry, emotion_known: true, start: [3.0, 2.6, 3.14]}
)";
    const en::sim::Scenario scenario = en::sim::parse_scenario(yaml, "consumer.yaml");
    en::sim::Runner runner;
    const en::sim::RunResult result = runner.run(scenario);
    std::cout << "reached_goal " << result.reached_goal << " path " << result.metrics.path_length_m << " m\n";
    return result.reached_goal ? 0 : 1;
}
