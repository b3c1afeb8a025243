// Fuzz target: the scenario loader (parse_scenario on YAML text) and Scenario::validate().
// The source name points into a private scratch folder that holds a small valid map "map.yaml", so that
// `world: {map: map.yaml}` is reachable. Only emonav::Error may come out.
#include <cstdint>
#include <string>
#include <string_view>

#include "emonav/core/error.hpp"
#include "emonav/sim/scenario.hpp"
#include "fuzz_support.hpp"

namespace {

std::string prepare_source() {
    auto& dir = emonav_fuzz::scratch();
    const std::string yaml =
        "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
        "free_thresh: 0.196\n";
    emonav_fuzz::write_file(dir.file("map.yaml"), yaml.data(), yaml.size());
    std::string pgm = "P5\n4 3\n255\n";
    pgm += std::string(12, static_cast<char>(254));
    pgm[pgm.size() - 1] = 0;
    emonav_fuzz::write_file(dir.file("map.pgm"), pgm.data(), pgm.size());
    return dir.file("scenario.yaml");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string source = prepare_source();
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const emonav::sim::Scenario s = emonav::sim::parse_scenario(text, source);
        s.validate();  // what parse_scenario returns is valid
        if (!(s.control_rate > 0.0) || !(s.duration > 0.0)) __builtin_trap();
    } catch (const emonav::Error&) {
    }
    return 0;
}
