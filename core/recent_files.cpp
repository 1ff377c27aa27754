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

namespace {

// A path the Open Recent menu may show and open: absolute, at most PATH_MAX, no control characters
// (a newline or escape in a menu label, a NUL cut short by the C API).
bool usableRecentPath(const std::string& p) {
    if (p.empty() || p.front() != '/' || p.size() > RecentFiles::kMaxPathBytes) return false;
    return std::none_of(p.begin(), p.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
}

}  // namespace

std::string RecentFiles::load() {
    entries_.clear();
    if (path_.empty()) return {};
    const Result<std::string> text = readOwnRegularFile(path_, kMaxFileBytes);
    if (!text) return text.error().code == ErrorCode::FileMissing ? std::string() : locatedMessage(text.error()) + "; ignored";
    // nlohmann's parser is iterative (no recursion however deep the text nests) and no value is used
    // before its type is checked.
    const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
    if (j.is_discarded() || !j.is_array()) return path_ + ": not a JSON array of paths; ignored";
    std::size_t dropped = 0;
    for (const auto& e : j) {
        if (!e.is_string() || !usableRecentPath(e.get_ref<const std::string&>())) {
            ++dropped;
            continue;
        }
        if (entries_.size() < kMaxEntries) entries_.push_back(e.get<std::string>());
    }
    return dropped == 0 ? std::string() : path_ + ": " + std::to_string(dropped) + " entries that are not absolute paths dropped";
}

Status RecentFiles::save() const {
    if (path_.empty()) return {};
    std::error_code ec;
    fs::create_directories(fs::path(path_).parent_path(), ec);
    return writeFileAtomically(path_, nlohmann::json(entries_).dump(2) + "\n");
}

Status RecentFiles::add(const std::string& path) {
    std::error_code ec;
    fs::path absolute = fs::absolute(path, ec);
    const std::string p = (ec ? fs::path(path) : absolute.lexically_normal()).string();
    entries_.erase(std::remove(entries_.begin(), entries_.end(), p), entries_.end());
    entries_.insert(entries_.begin(), p);
    if (entries_.size() > kMaxEntries) entries_.resize(kMaxEntries);
    return save();
}

Status RecentFiles::remove(const std::string& path) {
    entries_.erase(std::remove(entries_.begin(), entries_.end(), path), entries_.end());
    return save();
}

}  // namespace relevo
