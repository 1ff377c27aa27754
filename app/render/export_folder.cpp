// The export's folder, all or nothing: written into a fresh folder beside its place and renamed into
// place only when complete; an earlier export there is replaced, anything else refused.
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "app/render/export_parts.h"
#include "app/render/export_programs.h"
#include "core/atomic_file.h"

namespace relevo::export_detail {
namespace {

namespace fs = std::filesystem;

// The folder an export replaces, absolute and without a trailing slash (so that it has a parent).
fs::path exportFolder(const std::string& dir) {
    fs::path folder = fs::absolute(dir).lexically_normal();
    if (!folder.has_filename()) folder = folder.parent_path();
    return folder;
}

std::string withoutTrailingSlash(std::string dir) {
    while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
    return dir;
}

// Replaces every occurrence of from in text by to: messages name the folder the user asked for, not
// the temporary one that no longer exists.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size()) text.replace(at, from.size(), to);
    return text;
}

// The names an export writes at the top of its folder: its files, and the folders ("images") holding some.
bool isExportName(const std::string& name, const std::vector<ExportFile>& files, bool isFolder) {
    return std::any_of(files.begin(), files.end(), [&](const ExportFile& f) {
        const std::string top = fs::path(f.name).begin()->string();
        const bool inFolder = top != f.name;
        return top == name && inFolder == isFolder;
    });
}

// A name an earlier export (of any material) may have written: uniforms.json, README.md,
// material.glsl, mesh.bin, the programs' stages, the maps, and the images folder.
bool isEarlierExportName(const std::string& name, bool isFolder) {
    if (isFolder) return name == "images" || isExportTargetFolder(name);
    static const char* const kFixed[] = {"uniforms.json", "README.md", "material.glsl", "mesh.bin", "height.png", "height.exr", "normal.png", "normal.exr"};
    if (std::find(std::begin(kFixed), std::end(kFixed), name) != std::end(kFixed)) return true;
    const std::string ext = fs::path(name).extension().string();
    const bool stage = ext == ".vert" || ext == ".tesc" || ext == ".tese" || ext == ".frag" || ext == ".comp";
    return stage && std::any_of(std::begin(kExportedPrograms), std::end(kExportedPrograms),
                                [&](const ExportedProgram& p) { return fs::path(name).stem() == p.name; });
}

// Only a folder holding nothing but what an export writes may be replaced: an export never deletes
// anything else (relevo export -o ~ must not empty the home folder). The images folder may hold only files.
bool isEarlierExport(const fs::path& folder, const std::vector<ExportFile>& files) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        const std::string name = entry.path().filename().string();
        if (entry.is_symlink(ec)) return false;
        const bool isFolder = entry.is_directory(ec);
        if (!isExportName(name, files, isFolder) && !isEarlierExportName(name, isFolder)) return false;
        if (isFolder) {
            // A target's folder (vulkan/, hlsl/, msl/) only the files such a target writes.
            for (const auto& inner : fs::directory_iterator(entry.path(), ec))
                if (inner.is_symlink(ec) || !inner.is_regular_file(ec) ||
                    (name != "images" && !isExportTargetFile(name + "/" + inner.path().filename().string())))
                    return false;
        } else if (!entry.is_regular_file(ec)) {
            return false;
        }
    }
    return !ec;
}

// "cannot export to 'dir': why".
Diagnostic exportFailure(ErrorCode code, const std::string& dir, const std::string& why) {
    return Diagnostic::error(code, "cannot export to '" + dir + "': " + why);
}

// Why the export may not replace what is at folder (ok when it may, or nothing is there).
Status exportRefusal(const fs::path& folder, const std::string& dir, const std::vector<ExportFile>& files) {
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(folder, ec);
    if (status.type() == fs::file_type::not_found) return {};
    if (ec) return exportFailure(ErrorCode::FileIo, dir, ec.message());
    if (fs::is_symlink(status))
        return exportFailure(ErrorCode::WriteRefused, dir, "it is a symbolic link; refusing to replace it (--force replaces the link)");
    if (!fs::is_directory(status)) return exportFailure(ErrorCode::WriteRefused, dir, "it exists and is not a folder");
    if (!isEarlierExport(folder, files))
        return exportFailure(ErrorCode::WriteRefused, dir, "the folder holds files that are not a Relevo export's; refusing to replace it");
    return {};
}

// Every file of the export into staging, each through the one atomic writer (or its own writer, which uses it too).
Status writeExportFiles(const fs::path& staging, const std::vector<ExportFile>& files) {
    for (const ExportFile& f : files) {
        const fs::path path = staging / f.name;
        if (path.parent_path() != staging) {
            std::error_code ec;
            fs::create_directories(path.parent_path(), ec);
            if (ec) return Diagnostic::error(ErrorCode::FileIo, "cannot create '" + path.parent_path().string() + "': " + ec.message());
            ::chmod(path.parent_path().c_str(), 0755);
        }
        if (Status written = f.write ? f.write(path.string()) : writeFileAtomically(path.string(), f.contents); !written) return written;
    }
    return {};
}

// Puts the complete staging folder at folder; an earlier export there is moved aside first and
// removed only once the new one is in place (restored if that fails).
Status moveExportIntoPlace(const fs::path& staging, const fs::path& folder, const std::string& dir) {
    if (::rename(staging.c_str(), folder.c_str()) == 0) return {};  // nothing there, or an empty folder
    if (errno != ENOTEMPTY && errno != EEXIST) return exportFailure(ErrorCode::FileIo, dir, std::strerror(errno));
    std::string aside = (folder.parent_path() / ("." + folder.filename().string() + ".old-XXXXXX")).string();
    if (!::mkdtemp(aside.data()))
        return exportFailure(ErrorCode::FileIo, dir, std::string("cannot create a folder to move the earlier export to: ") + std::strerror(errno));
    if (::rename(folder.c_str(), aside.c_str()) != 0) {  // onto the empty folder mkdtemp made
        Diagnostic failed = exportFailure(ErrorCode::FileIo, dir, std::string("cannot move the earlier export aside: ") + std::strerror(errno));
        ::rmdir(aside.c_str());
        return failed;
    }
    if (::rename(staging.c_str(), folder.c_str()) != 0) {
        Diagnostic failed = exportFailure(ErrorCode::FileIo, dir, std::strerror(errno));
        ::rename(aside.c_str(), folder.c_str());
        return failed;
    }
    std::error_code ignored;
    fs::remove_all(aside, ignored);
    return {};
}

}  // namespace

Status writeExportAllOrNothing(const std::string& dir, const std::vector<ExportFile>& files) {
    const fs::path folder = exportFolder(dir);
    if (Status refusal = exportRefusal(folder, dir, files); !refusal) return refusal;
    std::error_code ec;
    fs::create_directories(folder.parent_path(), ec);
    if (ec) return Diagnostic::error(ErrorCode::FileIo, "cannot create '" + folder.parent_path().string() + "': " + ec.message());
    std::string pattern = (folder.parent_path() / ("." + folder.filename().string() + ".new-XXXXXX")).string();
    if (!::mkdtemp(pattern.data()))
        return exportFailure(ErrorCode::FileIo, dir,
                             "cannot create a temporary folder in '" + folder.parent_path().string() + "': " + std::strerror(errno));
    const fs::path staging(pattern);
    Status status = writeExportFiles(staging, files);
    if (status && ::chmod(staging.c_str(), 0755) != 0)  // mkdtemp's 0700 would hide the export from others
        status = exportFailure(ErrorCode::FileIo, dir, std::strerror(errno));
    if (status) status = moveExportIntoPlace(staging, folder, dir);
    if (!status) {
        Diagnostic error = std::move(status).error();
        error.message = replaced(error.message, staging.string(), withoutTrailingSlash(dir));
        fs::remove_all(staging, ec);
        return error;
    }
    return {};
}

}  // namespace relevo::export_detail
