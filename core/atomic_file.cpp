// Atomic replace via temporary file + fsync + rename, and bounded whole-file reads.
#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace relevo {
namespace {

std::string describeErrno() { return std::strerror(errno); }

// Removes the temporary file unless released: every early return leaves nothing behind.
struct TempFile {
    std::string path;
    int fd = -1;
    ~TempFile() {
        if (fd >= 0) ::close(fd);
        if (!path.empty()) ::unlink(path.c_str());
    }
};

}  // namespace

bool writeFileAtomically(const std::string& path, std::string_view contents, std::string& error,
                         const AtomicWriteHooks& hooks) {
    const std::filesystem::path target(path);
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    TempFile temp;
    std::string pattern = (folder / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
    temp.fd = ::mkstemp(pattern.data());
    if (temp.fd < 0) {
        error = "cannot save '" + path + "': cannot create a temporary file in '" + folder.string() + "': " + describeErrno();
        return false;
    }
    temp.path = pattern;

    // Keep the permissions of the file being replaced; new files get the usual rw-r--r--.
    struct stat existing {};
    const mode_t mode = ::stat(path.c_str(), &existing) == 0 ? (existing.st_mode & 07777) : 0644;
    ::fchmod(temp.fd, mode);

    const char* data = contents.data();
    std::size_t left = contents.size();
    while (left > 0) {
        const ssize_t n = ::write(temp.fd, data, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            error = "cannot save '" + path + "': write failed: " + (n < 0 ? describeErrno() : "no space written");
            return false;
        }
        data += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::fsync(temp.fd) != 0) {
        error = "cannot save '" + path + "': flush to disk failed: " + describeErrno();
        return false;
    }
    if (::close(temp.fd) != 0) {
        temp.fd = -1;
        error = "cannot save '" + path + "': " + describeErrno();
        return false;
    }
    temp.fd = -1;

    if (hooks.beforeRename) hooks.beforeRename();

    if (::rename(temp.path.c_str(), path.c_str()) != 0) {
        error = "cannot save '" + path + "': rename failed: " + describeErrno();
        return false;
    }
    temp.path.clear();  // it is the target now
    // Make the rename itself durable.
    if (int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY); dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
    return true;
}

bool readFile(const std::string& path, std::string& contents, std::string& error, std::size_t maxBytes) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        error = path + ": is a folder, not a file";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = path + ": cannot open: " + describeErrno();
        return false;
    }
    contents.clear();
    char buffer[65536];
    while (in) {
        in.read(buffer, sizeof buffer);
        contents.append(buffer, static_cast<std::size_t>(in.gcount()));
        if (contents.size() > maxBytes) {
            error = path + ": file larger than the limit of " + std::to_string(maxBytes) + " bytes";
            return false;
        }
    }
    if (in.bad()) {
        error = path + ": read failed";
        return false;
    }
    return true;
}

}  // namespace relevo
