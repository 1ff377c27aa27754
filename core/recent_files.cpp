// Recent files: a small JSON array in the user's config folder, written atomically.
#include "core/recent_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"

namespace relevo {
namespace fs = std::filesystem;

std::string relevoConfigDir() {
    const char* xdg = std::getenv("XDG_CONFIG_HOME");
    const char* home = std::getenv("HOME");
    if (xdg && *xdg) return (fs::path(xdg) / "relevo").string();
    if (home && *home) return (fs::path(home) / ".config" / "relevo").string();
    return {};
}

RecentFiles::RecentFiles(std::string path) : path_(std::move(path)) {
    if (path_.empty()) {
        const std::string dir = relevoConfigDir();
        if (!dir.empty()) path_ = (fs::path(dir) / "recent.json").string();
    }
}

void RecentFiles::load() {
    entries_.clear();
    if (path_.empty()) return;
    std::string text, error;
    if (!readFile(path_, text, error, 1 << 20)) return;
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_array()) return;
    for (const auto& e : j)
        if (e.is_string() && entries_.size() < kMaxEntries) entries_.push_back(e.get<std::string>());
}

bool RecentFiles::save(std::string& error) const {
    if (path_.empty()) return true;
    std::error_code ec;
    fs::create_directories(fs::path(path_).parent_path(), ec);
    return writeFileAtomically(path_, nlohmann::json(entries_).dump(2) + "\n", error);
}

bool RecentFiles::add(const std::string& path, std::string& error) {
    std::error_code ec;
    fs::path absolute = fs::absolute(path, ec);
    const std::string p = (ec ? fs::path(path) : absolute.lexically_normal()).string();
    entries_.erase(std::remove(entries_.begin(), entries_.end(), p), entries_.end());
    entries_.insert(entries_.begin(), p);
    if (entries_.size() > kMaxEntries) entries_.resize(kMaxEntries);
    return save(error);
}

bool RecentFiles::remove(const std::string& path, std::string& error) {
    entries_.erase(std::remove(entries_.begin(), entries_.end(), path), entries_.end());
    return save(error);
}

}  // namespace relevo
