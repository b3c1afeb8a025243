#pragma once
// Helpers shared by the fuzz targets: a private scratch folder per process and whole-file writes.
#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

namespace emonav_fuzz {

/// A folder of this process under $TMPDIR (or /tmp), created on first use and removed at exit.
class ScratchDir {
public:
    ScratchDir() {
        const char* tmp = std::getenv("TMPDIR");
        std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/emonav_fuzz_XXXXXX";
        if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ~ScratchDir() {
        const std::string cmd = "rm -rf '" + path_ + "'";
        if (std::system(cmd.c_str()) != 0) std::fputs("emonav_fuzz: could not remove the scratch folder\n", stderr);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::string& path() const { return path_; }
    std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

/// The process's scratch folder (fuzz targets may keep state across inputs; the library may not).
inline ScratchDir& scratch() {
    static ScratchDir dir;
    return dir;
}

inline void write_file(const std::string& path, const char* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(data, static_cast<std::streamsize>(size));
    if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace emonav_fuzz
