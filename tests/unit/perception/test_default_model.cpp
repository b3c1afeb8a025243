// The default leg model shipped in models/ (trained by scripts/train_leg_model on simulated scans).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

#include "emonav/perception/default_model.hpp"
#include "emonav/perception/leg_dataset.hpp"
#include "emonav/perception/leg_detector.hpp"
#include "scan_shapes.hpp"
#include "test_paths.hpp"

using namespace emonav;
using namespace emonav::perception;

namespace {
RandomForest default_model() {
    return RandomForest::load((test::source_dir() / "models/legs_default.forest").string(), kLegFeatureCount);
}
}  // namespace

TEST_CASE("the default leg model loads and separates legs from walls") {
    const auto forest = default_model();
    CHECK(forest.tree_count() == 100);
    CHECK(forest.description().find("seed=42") != std::string::npos);
    CHECK(forest.description().find("feature_set=robust") != std::string::npos);
    LegDetector detector(forest);
    // Two legs 0.3 m apart at 2 m in front of a wall, and a wall corner.
    const auto scan = test::cast_scan({{{2.0, 0.15}, 0.06}, {{2.0, -0.15}, 0.06}},
                                      {{{3.5, -3.0}, {3.5, 3.0}}, {{1.0, -2.0}, {3.0, -2.0}}});
    int legs = 0, walls = 0;
    for (const auto& c : detector.detect(scan)) {
        if (c.position.x() < 2.5 && std::abs(c.position.y()) < 0.3) {
            ++legs;
            CHECK(c.probability > 0.5f);
        } else if (c.points > 20) {
            ++walls;
            CHECK(c.probability < 0.5f);
        }
    }
    CHECK(legs == 2);
    CHECK(walls >= 3);
}

TEST_CASE("the default leg model on the real training scans") {
    const auto path = test::shared_file("data/legs/lt_train_scans.csv");
    EMONAV_SKIP_IF_EMPTY(path);
    const auto forest = default_model();
    LegSamples samples;
    extract_leg_samples(read_scans_csv(path.string()), {}, samples);
    std::vector<float> p(samples.set.rows());
    forest.predict_batch(samples.set.x.data(), samples.set.rows(), samples.set.dims, p.data());
    const auto m = evaluate_binary(p, samples.set.y);
    INFO("f1 " << m.f1 << " auc " << m.auc << " ap " << m.ap);
    // Simulated training, real test (measured: AUC 0.79, F1 0.18, AP 0.14).
    CHECK(m.auc > 0.75);
    CHECK(m.ap > 0.10);
}

TEST_CASE("the default model path honours EMONAV_LEG_MODEL and names what it tried") {
    const char* saved = std::getenv("EMONAV_LEG_MODEL");
    const std::string keep = saved ? saved : "";
    const std::string shipped = (test::source_dir() / "models/legs_default.forest").string();
    setenv("EMONAV_LEG_MODEL", shipped.c_str(), 1);
    CHECK(default_leg_model_path() == shipped);
    CHECK(default_leg_model_candidates().size() == 1);
    const std::string missing = (test::binary_dir() / "no_such_model.forest").string();
    setenv("EMONAV_LEG_MODEL", missing.c_str(), 1);
    try {
        default_leg_model_path();
        FAIL("no throw");
    } catch (const Error& e) {
        CHECK(std::string(e.what()).find(missing) != std::string::npos);
    }
    unsetenv("EMONAV_LEG_MODEL");
    // Without the variable: the program's own share/ folder, the configured prefix, the source tree.
    CHECK(default_leg_model_candidates().size() >= 2);
    CHECK_NOTHROW(RandomForest::load(default_leg_model_path(), kLegFeatureCount));
    if (saved) setenv("EMONAV_LEG_MODEL", keep.c_str(), 1);
}
