// The output-folder rule shared by emonav sim, study and soak (see output_folder.hpp).
#include "emonav/report/output_folder.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>
#include <vector>

#include "emonav/core/error.hpp"

namespace emonav::report {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kMarkerTitle = "emonav output folder";

/// What an earlier run's marker says.
struct Marker {
    bool present = false;         ///< a marker written by emonav
    bool complete = false;        ///< state complete (else the run was interrupted)
    std::set<std::string> files;  ///< relative paths of the files it wrote (when complete)
};

Marker read_marker(const fs::path& folder) {
    Marker m;
    std::ifstream in(folder / std::string(kOutputMarker));
    std::string line;
    if (!in || !std::getline(in, line) || line.rfind(kMarkerTitle, 0) != 0) return m;
    m.present = true;
    while (std::getline(in, line)) {
        if (line == "state: complete") m.complete = true;
        else if (line.rfind("file: ", 0) == 0) m.files.insert(line.substr(6));
    }
    return m;
}

void write_marker(const fs::path& folder, const std::string& command, const std::vector<std::string>* files) {
    const fs::path p = folder / std::string(kOutputMarker);
    std::ofstream out(p, std::ios::trunc);
    out << kMarkerTitle << " (written by " << command << "; the next emonav run into this folder replaces it whole)\n"
        << "state: " << (files ? "complete" : "running") << "\n";
    if (files)
        for (const std::string& f : *files) out << "file: " << f << "\n";
    out.flush();
    if (!out) throw field_error(folder.string(), "output folder", p.string(), "cannot write the marker file");
}

/// The first entry under `folder` (other than the marker) that the marker does not list, or "".
std::string first_foreign_entry(const fs::path& folder, const Marker& m) {
    std::error_code ec;
    for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->is_directory(ec) && !it->is_symlink(ec)) continue;
        const std::string rel = it->path().lexically_relative(folder).generic_string();
        if (rel == kOutputMarker) continue;
        if (!m.complete) continue;  // an interrupted run: everything is its own
        if (!m.files.count(rel)) return rel;
    }
    if (ec) return "(unreadable: " + ec.message() + ")";
    return "";
}

/// What the rule says of a path.
enum class Verdict { create, use_empty, replace };

Verdict judge(const std::string& path, const std::string& where) {
    require(!path.empty(), where, "path", path, "must not be empty");
    const fs::path folder(path);
    std::error_code ec;
    const fs::file_status status = fs::status(folder, ec);
    if (!fs::exists(status)) {
        // The nearest existing ancestor must be a folder (a file there makes creating impossible).
        for (fs::path up = folder.parent_path(); !up.empty(); up = up.parent_path()) {
            const fs::file_status s = fs::status(up, ec);
            if (!fs::exists(s)) continue;
            if (!fs::is_directory(s))
                throw field_error(where, "path", path, "cannot create the folder: " + up.string() + " is not a folder");
            break;
        }
        return Verdict::create;
    }
    if (!fs::is_directory(status)) throw field_error(where, "path", path, "exists and is not a folder");
    if (fs::is_empty(folder, ec)) return Verdict::use_empty;
    if (ec) throw field_error(where, "path", path, "cannot read the folder: " + ec.message());
    const Marker m = read_marker(folder);
    if (!m.present)
        throw field_error(where, "path", path,
                          "is not empty and was not written by emonav (no " + std::string(kOutputMarker) +
                              "); empty it or choose another folder, results of different runs are never mixed");
    const std::string foreign = first_foreign_entry(folder, m);
    if (!foreign.empty())
        throw field_error(where, "path", path,
                          "holds '" + printable(foreign) +
                              "', which the earlier emonav run did not write; move it away or choose another folder");
    return Verdict::replace;
}

}  // namespace

void OutputFolder::check(const std::string& path, const std::string& command) {
    judge(path, command + " output folder");
}

OutputFolder::OutputFolder(const std::string& path, std::string command) : path_(path), command_(std::move(command)) {
    const std::string where = command_ + " output folder";
    const fs::path folder(path);
    std::error_code ec;
    const Verdict verdict = judge(path, where);
    if (verdict == Verdict::create) {
        fs::create_directories(folder, ec);
        if (ec) throw field_error(where, "path", path, "cannot create the folder: " + ec.message());
    } else if (verdict == Verdict::replace) {
        // Everything in it is an earlier run's: replace it whole.
        std::vector<fs::path> entries;
        for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
            entries.push_back(it->path());
        for (const fs::path& e : entries) {
            fs::remove_all(e, ec);
            if (ec)
                throw field_error(where, "path", path,
                                  "cannot remove the earlier run's " + e.string() + ": " + ec.message());
        }
    }
    if (::access(folder.c_str(), W_OK | X_OK) != 0) throw field_error(where, "path", path, "is not writable");
    write_marker(folder, command_, nullptr);
}

std::string OutputFolder::file(std::string_view relative) const { return (fs::path(path_) / relative).string(); }

void OutputFolder::seal() const {
    const fs::path folder(path_);
    std::vector<std::string> files;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->is_directory(ec)) continue;
        const std::string rel = it->path().lexically_relative(folder).generic_string();
        if (rel != kOutputMarker) files.push_back(rel);
    }
    if (ec) throw field_error(command_ + " output folder", "path", path_, "cannot list the folder: " + ec.message());
    std::sort(files.begin(), files.end());
    write_marker(folder, command_, &files);
}

void require_writable_file(const std::string& path, std::string_view what) {
    require(!path.empty(), what, "path", path, "must not be empty");
    const fs::path p(path);
    const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    std::error_code ec;
    if (!fs::is_directory(parent, ec))
        throw field_error(what, "path", path, "its folder " + parent.string() + " does not exist");
    if (::access(parent.c_str(), W_OK | X_OK) != 0)
        throw field_error(what, "path", path, "its folder " + parent.string() + " is not writable");
    const fs::file_status status = fs::status(p, ec);
    if (fs::exists(status)) {
        if (!fs::is_regular_file(status)) throw field_error(what, "path", path, "exists and is not a regular file");
        if (::access(p.c_str(), W_OK) != 0) throw field_error(what, "path", path, "exists and is not writable");
    }
}

}  // namespace emonav::report
