// Autosave: <dir>/<stem>-<hash>.autosave for a document, <dir>/untitled-<session>.autosave for unsaved
// work. Line 1 is {"format": "relevo-recovery", "version": 2, "document": canonical path}; the rest is
// the preset exactly as a preset file holds it, so it is read by parsePreset under the preset limits.
#include "core/autosave.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>

#include "core/atomic_file.h"
#include "core/limits.h"
#include "core/recent_files.h"

namespace relevo {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view kRecoveryFormat = "relevo-recovery";
constexpr int kRecoveryVersion = 2;  // 1: one JSON object holding the preset (files ending .autosave.json)
constexpr std::string_view kSuffix = ".autosave";
constexpr std::string_view kUntitledPrefix = "untitled-";

// FNV-1a, 64 bits: unlike std::hash, the same in every build, so a file written by one version of
// Relevo is found by the next.
std::uint64_t fnv1a(std::string_view text) {
    std::uint64_t h = 14695981039346656037ull;
    for (const char c : text) {
        h ^= static_cast<unsigned char>(c);
        h *= 1099511628211ull;
    }
    return h;
}

std::string hex16(std::uint64_t v) {
    char out[17];
    std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(v));
    return out;
}

// A random id for this session's unsaved work: two editors running at once never share a file.
std::string newSessionId() {
    std::random_device device;
    const std::uint64_t v = (static_cast<std::uint64_t>(device()) << 32) ^ device();
    return hex16(v);
}

// The document's file stem, reduced to characters safe in a file name and short enough that the
// whole name stays far below NAME_MAX; only for people reading the folder, the hash is the key.
std::string safeStem(const std::string& canonical) {
    std::string stem = fs::path(canonical).stem().string().substr(0, 64);
    for (char& c : stem)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
    return stem.empty() ? std::string("_") : stem;
}

// Is name one this code gives unsaved work: untitled-<16 hex digits>.autosave?
bool isUntitledName(const std::string& name) {
    const std::size_t idLength = 16;
    if (name.size() != kUntitledPrefix.size() + idLength + kSuffix.size()) return false;
    if (name.compare(0, kUntitledPrefix.size(), kUntitledPrefix) != 0) return false;
    if (name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0) return false;
    const std::string id = name.substr(kUntitledPrefix.size(), idLength);
    return std::all_of(id.begin(), id.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)) || (c >= 'a' && c <= 'f'); });
}

// The header line: format, version and the recorded document (returned), each of the right type. The
// parser is nlohmann's (iterative: no recursion however deep the text nests) on at most
// kRecoveryHeaderBytes, and only these three scalar fields are read, so no shape of header can throw
// or recurse.
Result<std::string> readHeader(std::string_view line) {
    const auto notRecovery = [](std::string why) { return Diagnostic::error(ErrorCode::Schema, std::move(why)); };
    const nlohmann::json j = nlohmann::json::parse(line.begin(), line.end(), nullptr, false);
    if (j.is_discarded() || !j.is_object()) return notRecovery("not a recovery file: line 1 is not a JSON object");
    const auto format = j.find("format"), version = j.find("version"), doc = j.find("document");
    if (format == j.end() || !format->is_string() || format->get_ref<const std::string&>() != kRecoveryFormat)
        return notRecovery("not a recovery file: expected \"format\": \"" + std::string(kRecoveryFormat) + "\" on line 1");
    if (version == j.end() || !version->is_number_integer() || version->get<std::int64_t>() != kRecoveryVersion)
        return notRecovery("a recovery file of another version (this one reads version " + std::to_string(kRecoveryVersion) + ")");
    if (doc == j.end() || !doc->is_string()) return notRecovery("not a recovery file: line 1 has no \"document\" string");
    return doc->get<std::string>();
}

// The preset part: parsePreset, with every limit of a preset file; the first error is the reason.
Result<Preset> readPresetPart(std::string_view text, const std::string& file) {
    PresetLoad load = parsePreset(text, file);
    if (load.preset) return std::move(*load.preset);
    for (const Diagnostic& d : load.diagnostics)
        if (d.severity == Severity::Error)
            return Diagnostic::error(d.code, "the preset in it does not load: " + (d.pointer.empty() ? std::string() : d.pointer + ": ") +
                                                 d.message);
    return Diagnostic::error(ErrorCode::Internal, "the preset in it does not load");
}

// The checks of a recovery file's text, in order: the header line, the document it records (which
// must be expectedDocument), then the preset.
Result<Preset> checkRecoveryText(std::string_view text, const std::string& file, const std::string& expectedDocument) {
    const std::size_t newline = text.find('\n');
    if (newline == std::string_view::npos || newline >= kRecoveryHeaderBytes)
        return Diagnostic::error(ErrorCode::Schema,
                                 "not a recovery file: no header line within the first " + std::to_string(kRecoveryHeaderBytes) + " bytes");
    Result<std::string> document = readHeader(text.substr(0, newline));
    if (!document) return std::move(document).error();
    // The name was derived from expectedDocument; a file recording another path is not this document's.
    if (*document != expectedDocument)
        return Diagnostic::error(ErrorCode::Schema,
                                 "it records the document '" + *document + "', not '" + expectedDocument + "' its name is for");
    return readPresetPart(text.substr(newline + 1), file);
}

}  // namespace

double autosaveIntervalSeconds() {
    if (const char* v = std::getenv("RELEVO_AUTOSAVE_SECONDS")) {
        char* end = nullptr;
        const double s = std::strtod(v, &end);
        if (end != v && s > 0) return s;
    }
    return 60.0;
}

Autosave::Autosave(std::string dir) : dir_(std::move(dir)), session_(newSessionId()) {
    if (dir_.empty()) {
        const std::string config = relevoConfigDir();
        if (!config.empty()) dir_ = (fs::path(config) / "recovery").string();
    }
}

std::string Autosave::canonicalDocument(const std::string& documentPath) {
    if (documentPath.empty()) return {};
    std::error_code ec;
    const fs::path absolute = fs::absolute(documentPath, ec);
    if (ec) return fs::path(documentPath).lexically_normal().string();
    const fs::path canonical = fs::weakly_canonical(absolute, ec);
    return (ec ? absolute.lexically_normal() : canonical).string();
}

std::string Autosave::recoveryPath(const std::string& documentPath) const {
    if (dir_.empty()) return {};
    if (documentPath.empty()) return (fs::path(dir_) / (std::string(kUntitledPrefix) + session_ + std::string(kSuffix))).string();
    const std::string canonical = canonicalDocument(documentPath);
    return (fs::path(dir_) / (safeStem(canonical) + "-" + hex16(fnv1a(canonical)) + std::string(kSuffix))).string();
}

Status Autosave::write(const Preset& preset, const std::string& documentPath) const {
    const std::string path = recoveryPath(documentPath);
    if (path.empty()) return {};
    nlohmann::ordered_json header;
    header["format"] = kRecoveryFormat;
    header["version"] = kRecoveryVersion;
    header["document"] = canonicalDocument(documentPath);
    std::string line;
    try {
        line = header.dump();
    } catch (const nlohmann::json::exception&) {
        // JSON strings are UTF-8; a path that is not has no exact JSON form to compare when reading.
        return Diagnostic::error(ErrorCode::FileIo, "not autosaved: the document's path is not UTF-8").inFile(path);
    }
    const std::string text = serializePreset(preset);
    // What would be refused when reading is not written.
    if (line.size() >= kRecoveryHeaderBytes || text.size() > limits::kPresetFileBytes)
        return Diagnostic::error(ErrorCode::Limit, "not autosaved: the material is larger than the preset limit of " +
                                                       std::to_string(limits::kPresetFileBytes) + " bytes")
            .inFile(path);
    std::error_code ec;
    fs::create_directories(dir_, ec);
    return writeFileAtomically(path, line + "\n" + text);
}

bool Autosave::discard(const std::string& documentPath) const {
    const std::string path = recoveryPath(documentPath);
    if (path.empty()) return true;
    std::error_code ec;
    fs::remove(path, ec);  // a link planted there is removed itself, never its target
    return !fs::exists(fs::symlink_status(path, ec));
}

Result<Autosave::Recovery> Autosave::readRecovery(const std::string& file, const std::string& expectedDocument) {
    Result<std::string> text = readOwnRegularFile(file, kRecoveryHeaderBytes + limits::kPresetFileBytes);
    if (!text) return std::move(text).error();
    Result<Preset> preset = checkRecoveryText(*text, file, expectedDocument);
    if (!preset) return std::move(preset).error().inFile(file);
    return Recovery{file, expectedDocument, std::move(*preset)};
}

std::vector<Autosave::Recovery> Autosave::pending(const std::string& documentPath, std::vector<std::string>* ignored) const {
    if (dir_.empty()) return {};
    if (documentPath.empty()) return pendingUntitled(ignored);
    Result<Recovery> r = readRecovery(recoveryPath(documentPath), canonicalDocument(documentPath));
    if (r) return {std::move(*r)};
    if (r.error().code != ErrorCode::FileMissing && ignored) ignored->push_back(locatedMessage(r.error()));
    return {};
}

std::vector<Autosave::Recovery> Autosave::pendingUntitled(std::vector<std::string>* ignored) const {
    std::vector<std::pair<fs::file_time_type, Recovery>> found;
    const std::string own = fs::path(recoveryPath("")).filename().string();
    std::size_t examined = 0, skipped = 0;
    std::error_code ec;
    for (auto it = fs::directory_iterator(dir_, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
        const std::string name = it->path().filename().string();
        // Only names of unsaved work are candidates; this session's own file is live work, not a leftover.
        if (!isUntitledName(name) || name == own) continue;
        if (++examined > kUntitledCandidates) {
            ++skipped;
            continue;
        }
        Result<Recovery> r = readRecovery(it->path().string(), "");
        if (!r) {
            if (ignored) ignored->push_back(locatedMessage(r.error()));
            continue;
        }
        std::error_code timeError;  // only orders the offers: a failure sorts the file last
        const fs::file_time_type when = fs::last_write_time(it->path(), timeError);
        found.emplace_back(when, std::move(*r));
    }
    if (skipped > 0 && ignored)
        ignored->push_back(dir_ + ": " + std::to_string(skipped) + " more recovery files of unsaved work left unread (at most " +
                           std::to_string(kUntitledCandidates) + " are read at one start)");
    std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<Recovery> out;
    for (auto& f : found) out.push_back(std::move(f.second));
    return out;
}

}  // namespace relevo
