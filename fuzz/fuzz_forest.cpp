// Fuzz target: the random-forest model loader (emonav_forest v1 text). A forest that loads must predict
// probabilities in [0, 1] for any input vector, in predict(), predict_batch() and vote_fraction().
// Only emonav::Error may come out of load().
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "emonav/core/error.hpp"
#include "emonav/perception/random_forest.hpp"

namespace ep = emonav::perception;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    ep::RandomForest forest;
    try {
        forest = ep::RandomForest::load(in, "fuzz.forest");
    } catch (const emonav::Error&) {
        return 0;
    }
    if (forest.empty() || forest.input_count() == 0 || forest.input_count() > 4096) return 0;
    const std::size_t n = forest.input_count();
    const float specials[] = {
        0.0f, -1e30f, 1e30f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), 0.5f};
    std::vector<float> rows(n * 6);
    for (std::size_t r = 0; r < 6; ++r)
        for (std::size_t i = 0; i < n; ++i) rows[r * n + i] = specials[(r + i) % 6];
    std::vector<float> batch(6);
    forest.predict_batch(rows.data(), 6, n, batch.data());
    for (std::size_t r = 0; r < 6; ++r) {
        const float p = forest.predict(rows.data() + r * n);
        const float v = forest.vote_fraction(rows.data() + r * n);
        if (!(p >= 0.0f && p <= 1.0f) || !(v >= 0.0f && v <= 1.0f)) __builtin_trap();
        if (p != batch[r]) __builtin_trap();
    }
    // Saving what was loaded and loading it again gives the same predictions.
    std::stringstream round;
    forest.save(round);
    const ep::RandomForest again = ep::RandomForest::load(round, "round-trip");
    for (std::size_t r = 0; r < 6; ++r)
        if (again.predict(rows.data() + r * n) != batch[r]) __builtin_trap();
    return 0;
}
