#include <catch2/catch.hpp>

#include <cstring>
#include <random>
#include <sstream>

#include "emonav/perception/random_forest.hpp"

using namespace emonav;
using namespace emonav::perception;

namespace {
TrainingSet make_xor(std::size_t n, unsigned seed, std::size_t noise_dims = 3) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    TrainingSet t;
    t.dims = 2 + noise_dims;
    std::vector<float> row(t.dims);
    for (std::size_t i = 0; i < n; ++i) {
        for (auto& v : row) v = u(rng);
        t.add(row.data(), (row[0] > 0.0f) != (row[1] > 0.0f) ? 1 : 0);
    }
    return t;
}

double accuracy(const RandomForest& f, const TrainingSet& t) {
    std::size_t ok = 0;
    for (std::size_t i = 0; i < t.rows(); ++i) ok += ((f.predict(t.row(i)) > 0.5f) == (t.y[i] == 1));
    return static_cast<double>(ok) / static_cast<double>(t.rows());
}

std::string saved(const RandomForest& f) {
    std::ostringstream out;
    f.save(out);
    return out.str();
}

std::string load_error(const std::string& text, std::size_t expected = 0) {
    std::istringstream in(text);
    try {
        RandomForest::load(in, "m.forest", expected);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("forest learns a separable threshold exactly") {
    TrainingSet t;
    t.dims = 3;
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < 400; ++i) {
        float r[3] = {u(rng), u(rng), u(rng)};
        t.add(r, r[1] > 0.6f ? 1 : 0);
    }
    ForestParams p;
    p.trees = 20;
    p.features_per_split = 3;
    OutOfBag oob;
    const auto f = RandomForest::train(t, p, &oob);
    CHECK(accuracy(f, t) == 1.0);
    CHECK(oob.scored > 350);
    CHECK(oob.accuracy > 0.97);
    float lo[3] = {0.5f, 0.55f, 0.5f}, hi[3] = {0.5f, 0.65f, 0.5f};
    CHECK(f.predict(lo) < 0.1f);
    CHECK(f.predict(hi) > 0.9f);
    CHECK(f.tree_count() == 20);
    CHECK(f.input_count() == 3);
}

TEST_CASE("forest learns XOR with distractor features") {
    const auto train = make_xor(2000, 3);
    const auto test = make_xor(1000, 4);
    ForestParams p;
    p.trees = 50;
    OutOfBag oob;
    const auto f = RandomForest::train(train, p, &oob);
    CHECK(accuracy(f, test) > 0.95);
    CHECK(oob.accuracy > 0.93);
    // A depth-1 forest cannot represent XOR.
    p.max_depth = 1;
    CHECK(accuracy(RandomForest::train(train, p), test) < 0.75);
}

TEST_CASE("forest training is deterministic and thread-count independent") {
    const auto train = make_xor(800, 5);
    ForestParams p;
    p.trees = 16;
    p.threads = 1;
    const std::string one = saved(RandomForest::train(train, p));
    p.threads = 3;
    const std::string three = saved(RandomForest::train(train, p));
    CHECK(one == three);
    p.seed = 43;
    CHECK(saved(RandomForest::train(train, p)) != one);
}

TEST_CASE("forest class balancing raises minority recall") {
    std::mt19937 rng(9);
    std::normal_distribution<float> g(0.0f, 1.0f);
    TrainingSet t;
    t.dims = 2;
    for (int i = 0; i < 3000; ++i) {
        const bool pos = i % 20 == 0;
        float r[2] = {g(rng) + (pos ? 1.5f : 0.0f), g(rng)};
        t.add(r, pos ? 1 : 0);
    }
    auto recall = [&](const RandomForest& f) {
        std::size_t tp = 0, pos = 0;
        for (std::size_t i = 0; i < t.rows(); ++i)
            if (t.y[i]) {
                ++pos;
                tp += f.predict(t.row(i)) > 0.5f;
            }
        return static_cast<double>(tp) / static_cast<double>(pos);
    };
    ForestParams p;
    p.trees = 30;
    p.max_depth = 4;
    p.balance = ClassBalance::none;
    const double r_none = recall(RandomForest::train(t, p));
    p.balance = ClassBalance::weighted;
    const double r_bal = recall(RandomForest::train(t, p));
    CHECK(r_bal > r_none + 0.3);
}

TEST_CASE("forest active features restrict the splits") {
    const auto train = make_xor(600, 6);
    ForestParams p;
    p.trees = 10;
    p.active_features = {2, 3};
    const auto f = RandomForest::train(train, p);
    for (const auto& n : f.nodes()) CHECK((n.feature < 0 || n.feature == 2 || n.feature == 3));
    p.active_features = {7};
    CHECK_THROWS_AS(RandomForest::train(train, p), Error);
}

TEST_CASE("forest rejects bad training input") {
    TrainingSet t;
    t.dims = 1;
    t.x = {1.0f, 2.0f};
    t.y = {0, 0};
    ForestParams p;
    CHECK_THROWS_WITH(RandomForest::train(t, p), Catch::Contains("both classes"));
    t.y[1] = 1;
    t.x.push_back(NAN);
    t.y.push_back(1);
    CHECK_THROWS_WITH(RandomForest::train(t, p), Catch::Contains("non-finite"));
    p.trees = 0;
    CHECK_THROWS_WITH(RandomForest::train(t, p), Catch::Contains("ForestParams: trees = 0"));
}

TEST_CASE("forest save and load round trip gives bit-exact predictions") {
    const auto train = make_xor(1500, 7);
    ForestParams p;
    p.trees = 25;
    auto f = RandomForest::train(train, p);
    f.set_description("xor test, seed 42");
    std::stringstream io;
    f.save(io);
    const auto g = RandomForest::load(io, "mem", train.dims);
    REQUIRE(g.node_count() == f.node_count());
    CHECK(g.description() == "xor test, seed 42");
    const auto test = make_xor(2000, 8);
    for (std::size_t i = 0; i < test.rows(); ++i) {
        const float a = f.predict(test.row(i)), b = g.predict(test.row(i));
        CHECK(std::memcmp(&a, &b, sizeof a) == 0);
    }
    CHECK(saved(g) == saved(f));
    // Batch inference is bit-identical to single-sample inference (any batch size, any stride).
    for (std::size_t rows : {1u, 7u, 8u, 9u, 33u}) {
        std::vector<float> out(rows, -1.0f);
        g.predict_batch(test.x.data(), rows, test.dims, out.data());
        for (std::size_t i = 0; i < rows; ++i) {
            const float a = f.predict(test.row(i));
            CHECK(std::memcmp(&a, &out[i], sizeof a) == 0);
        }
    }
    // The branch-free walk reaches the same leaf as the node-by-node walk.
    for (std::size_t i = 0; i < 200; ++i) {
        const float* x = test.row(i);
        double sum = 0.0;
        for (std::uint32_t r : f.roots()) {
            std::uint32_t k = r;
            while (f.nodes()[k].feature >= 0)
                k = f.nodes()[k].left + (x[f.nodes()[k].feature] > f.nodes()[k].value ? 1 : 0);
            sum += f.nodes()[k].value;
        }
        CHECK(f.predict(x) == Approx(sum / static_cast<double>(f.tree_count())).epsilon(1e-5));
    }
}

TEST_CASE("forest load rejects truncated garbled and mismatched files") {
    const auto train = make_xor(300, 10);
    ForestParams p;
    p.trees = 3;
    p.max_depth = 4;
    const std::string text = saved(RandomForest::train(train, p));
    // Every truncation at a line boundary, and a sample of mid-line cuts, throws emonav::Error.
    for (std::size_t cut = 0; cut < text.size(); ++cut) {
        if (text[cut] != '\n' && cut % 7 != 0) continue;
        const std::string part = text.substr(0, cut);
        if (part == text.substr(0, text.size() - 1)) continue;  // only the final newline missing: still complete
        INFO("cut at " << cut);
        CHECK(!load_error(part).empty());
    }
    CHECK(load_error(text, 5).empty());
    CHECK(load_error(text, 29).find("does not match the expected feature count 29") != std::string::npos);
    CHECK(load_error("hello 1\n").find("m.forest:1: magic") != std::string::npos);
    CHECK(load_error("emonav_forest 3\n").find("m.forest:1: version = 3") != std::string::npos);
    const std::string head = "emonav_forest 1\ninputs 2\ndescription \ntrees 1\n";
    CHECK(load_error(head + "tree 0 3\n0 0x1p-1 1\n-1 0x0p+0 0\n-1 0x1p+0 0\nend\n").empty());
    CHECK(load_error(head + "tree 0 3\n5 0x1p-1 1\n-1 0x0p+0 0\n-1 0x1p+0 0\nend\n").find("m.forest:6: feature = 5") !=
          std::string::npos);
    CHECK(load_error(head + "tree 0 3\n0 0x1p-1 0\n-1 0x0p+0 0\n-1 0x1p+0 0\nend\n").find("left = 0") !=
          std::string::npos);
    CHECK(load_error(head + "tree 0 5\n0 0x1p-1 1\n0 0x1p-2 3\n0 0x1p-2 3\n-1 0 0\n-1 1 0\nend\n")
              .find("already has a parent") != std::string::npos);
    CHECK(load_error(head + "tree 0 3\n0 0x1p-1 2\n-1 0x0p+0 0\n-1 0x1p+0 0\nend\n").find("left = 2") !=
          std::string::npos);
    CHECK(load_error(head + "tree 0 3\n0 0x1p-1 1\n-1 2.0 0\n-1 0x1p+0 0\nend\n").find("leaf value") !=
          std::string::npos);
    CHECK(load_error(head + "tree 0 3\n0 nan 1\n-1 0 0\n-1 1 0\nend\n").find("threshold") != std::string::npos);
    CHECK(load_error(head + "tree 0 3\n0 abc 1\n-1 0 0\n-1 1 0\nend\n").find("value = 'abc'") != std::string::npos);
    // Numbers beyond their type, and garbage bytes: the real reason, the bytes escaped.
    CHECK(load_error(head + "tree 0 3\n0 1e300 1\n-1 0 0\n-1 1 0\nend\n")
              .find("value = '1e300': outside the range of a 32-bit float") != std::string::npos);
    CHECK(load_error(head + "tree 0 3\n0 0.5 99999999999\n-1 0 0\n-1 1 0\nend\n")
              .find("left = '99999999999': outside the integer range [0, 4294967295]") != std::string::npos);
    CHECK(load_error(std::string("\x89PNG\r\n\x1a\n\x00\xff", 10)).find("m.forest:1: magic = '\\x89PNG'") !=
          std::string::npos);
    CHECK(load_error(head + "tree 0 3\n0 0.5 1\n-1 0 0\n-1 1 0\nEND\n").find("expected 'end'") != std::string::npos);
    CHECK(load_error(head + "tree 1 3\n").find("tree index") != std::string::npos);
    CHECK(load_error("emonav_forest 1\ninputs 0\n").find("inputs = 0") != std::string::npos);
    CHECK_THROWS_AS(RandomForest::load("no/such.forest"), Error);
    RandomForest empty;
    std::ostringstream out;
    CHECK_THROWS_AS(empty.save(out), Error);
}
