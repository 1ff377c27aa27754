// Autosave: <dir>/<stem>-<hash>.autosave.json holding {"document": path, "preset": {...}}.
#include "core/autosave.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/recent_files.h"

namespace relevo {
namespace fs = std::filesystem;

double autosaveIntervalSeconds() {
    if (const char* v = std::getenv("RELEVO_AUTOSAVE_SECONDS")) {
        char* end = nullptr;
        const double s = std::strtod(v, &end);
        if (end != v && s > 0) return s;
    }
    return 60.0;
}

Autosave::Autosave(std::string dir) : dir_(std::move(dir)) {
    if (dir_.empty()) {
        const std::string config = relevoConfigDir();
        if (!config.empty()) dir_ = (fs::path(config) / "recovery").string();
    }
}

std::string Autosave::recoveryPath(const std::string& documentPath) const {
    if (dir_.empty()) return {};
    std::string stem = documentPath.empty() ? "untitled" : fs::path(documentPath).stem().string();
    for (char& c : stem)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
    std::error_code ec;
    const std::string key = documentPath.empty() ? std::string() : fs::absolute(documentPath, ec).lexically_normal().string();
    char hash[17];
    std::snprintf(hash, sizeof hash, "%08zx", std::hash<std::string>{}(key) & 0xffffffffu);
    return (fs::path(dir_) / (stem + "-" + hash + ".autosave.json")).string();
}

bool Autosave::write(const Preset& preset, const std::string& documentPath, std::string& error) const {
    const std::string path = recoveryPath(documentPath);
    if (path.empty()) return true;
    std::error_code ec;
    fs::create_directories(dir_, ec);
    nlohmann::ordered_json j;
    j["format"] = "relevo-recovery";
    j["document"] = documentPath.empty() ? std::string() : fs::absolute(documentPath, ec).lexically_normal().string();
    j["preset"] = nlohmann::ordered_json::parse(serializePreset(preset));
    return writeFileAtomically(path, j.dump(1) + "\n", error);
}

bool Autosave::discard(const std::string& documentPath) const {
    const std::string path = recoveryPath(documentPath);
    if (path.empty()) return true;
    std::error_code ec;
    fs::remove(path, ec);
    return !fs::exists(path, ec);
}

std::vector<Autosave::Recovery> Autosave::pending() const {
    std::vector<std::pair<fs::file_time_type, Recovery>> found;
    std::error_code ec;
    if (dir_.empty() || !fs::is_directory(dir_, ec)) return {};
    for (const auto& entry : fs::directory_iterator(dir_, ec)) {
        const std::string name = entry.path().filename().string();
        const std::string suffix = ".autosave.json";
        if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
        std::string text, error;
        if (!readFile(entry.path().string(), text, error, 64u << 20)) continue;
        const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
        if (!j.is_object() || !j.contains("preset")) continue;
        PresetLoad load = parsePreset(j["preset"].dump(), entry.path().string());
        if (!load.preset) continue;
        Recovery r{entry.path().string(), j.value("document", std::string()), std::move(*load.preset)};
        found.emplace_back(entry.last_write_time(ec), std::move(r));
    }
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<Recovery> out;
    for (auto& f : found) out.push_back(std::move(f.second));
    return out;
}

}  // namespace relevo
