// Locating the shipped leg-detector model.
#include "emonav/perception/default_model.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "emonav/core/error.hpp"

#ifndef EMONAV_MODEL_INSTALL_DIR
#define EMONAV_MODEL_INSTALL_DIR ""
#endif
#ifndef EMONAV_MODEL_SOURCE_DIR
#define EMONAV_MODEL_SOURCE_DIR ""
#endif

namespace emonav::perception {

namespace {

constexpr const char* kModelFile = "legs_default.forest";

bool readable(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return in.good();
}

}  // namespace

std::vector<std::string> default_leg_model_candidates() {
    std::vector<std::string> out;
    if (const char* env = std::getenv("EMONAV_LEG_MODEL"); env != nullptr && *env != '\0') {
        out.emplace_back(env);
        return out;  // an explicit choice is never overridden by a fall-back
    }
    std::error_code ec;
    const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);  // Linux
    if (!ec && program.has_parent_path())
        out.push_back((program.parent_path().parent_path() / "share/emonav/models" / kModelFile).string());
    for (const char* dir : {EMONAV_MODEL_INSTALL_DIR, EMONAV_MODEL_SOURCE_DIR})
        if (*dir != '\0') out.push_back(std::string(dir) + "/" + kModelFile);
    return out;
}

std::string default_leg_model_path() {
    const std::vector<std::string> candidates = default_leg_model_candidates();
    std::string tried;
    for (const auto& c : candidates) {
        if (readable(c)) return c;
        tried += (tried.empty() ? "" : ", ") + c;
    }
    throw Error("default leg model: no readable " + std::string(kModelFile) +
                " (looked at: " + (tried.empty() ? std::string("nothing configured") : tried) +
                "); set EMONAV_LEG_MODEL to a forest file or pass one explicitly");
}

}  // namespace emonav::perception
