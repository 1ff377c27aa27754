// Atomic replace via temporary file + fsync + rename, and bounded whole-file reads.
#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>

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

// What kind of file system entry st describes, for messages.
const char* entryKind(const struct stat& st) {
    if (S_ISDIR(st.st_mode)) return "a folder";
    if (S_ISLNK(st.st_mode)) return "a symbolic link";
    if (S_ISFIFO(st.st_mode)) return "a FIFO";
    if (S_ISCHR(st.st_mode)) return "a character device";
    if (S_ISBLK(st.st_mode)) return "a block device";
    if (S_ISSOCK(st.st_mode)) return "a socket";
    return "a regular file";
}

// Read-only means no write permission for this process, or no write bit at all: root passes access()
// for every file, yet a file chmod'ed a-w is still one its owner asked to keep.
bool isReadOnly(const std::string& path, const struct stat& st) {
    return ::access(path.c_str(), W_OK) != 0 || (st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0;
}

}  // namespace

std::string replaceRefusal(const std::string& path, const AtomicWriteOptions& options) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0)
        return errno == ENOENT ? "" : "cannot save '" + path + "': " + describeErrno();
    const std::string prefix = "cannot save '" + path + "': it is ";
    // A rename cannot replace a folder, and replacing a device node (/dev/null as root) breaks the system.
    if (S_ISDIR(st.st_mode) || S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) || S_ISSOCK(st.st_mode))
        return prefix + entryKind(st) + ", not a regular file";
    if (options.force) return "";
    if (!S_ISREG(st.st_mode))
        return prefix + entryKind(st) + ", not a regular file; refusing to replace it (--force replaces it with a regular file)";
    if (isReadOnly(path, st)) return prefix + "read-only; refusing to replace it (--force replaces it)";
    return "";
}

bool writeFileAtomically(const std::string& path, std::string_view contents, std::string& error,
                         const AtomicWriteHooks& hooks, const AtomicWriteOptions& options) {
    if (std::string refusal = replaceRefusal(path, options); !refusal.empty()) {
        error = refusal;
        return false;
    }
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

    // Keep the permissions of the regular file being replaced (lstat: never a link's target's);
    // new files get the usual rw-r--r--.
    struct stat existing {};
    const bool replacesRegular = ::lstat(path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode);
    ::fchmod(temp.fd, replacesRegular ? (existing.st_mode & 07777) : 0644);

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

namespace {

// Why the open file fd may not be read as one of this user's own small files ("" when it may).
std::string ownRegularFileRefusal(int fd, std::size_t maxBytes) {
    struct stat st {};
    if (::fstat(fd, &st) != 0) return "cannot stat: " + describeErrno();
    if (!S_ISREG(st.st_mode)) return std::string("it is ") + entryKind(st) + ", not a regular file";
    if (st.st_uid != ::geteuid())
        return "owned by user " + std::to_string(st.st_uid) + ", not by this user (" + std::to_string(::geteuid()) + ")";
    if (static_cast<std::uintmax_t>(st.st_size) > maxBytes)
        return "file larger than the limit of " + std::to_string(maxBytes) + " bytes";
    return "";
}

// Reads fd to its end, failing once more than maxBytes arrive (the file may grow after fstat).
bool readAtMost(int fd, std::size_t maxBytes, std::string& contents, std::string& why) {
    contents.clear();
    char buffer[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            why = "read failed: " + describeErrno();
            return false;
        }
        if (n == 0) return true;
        contents.append(buffer, static_cast<std::size_t>(n));
        if (contents.size() > maxBytes) {
            why = "file larger than the limit of " + std::to_string(maxBytes) + " bytes";
            return false;
        }
    }
}

}  // namespace

bool readFile(const std::string& path, std::string& contents, std::string& error, std::size_t maxBytes) {
    // O_NONBLOCK: opening a FIFO with no writer returns at once (a blocking open waits forever); FIFOs
    // and devices are then refused before any read, like folders.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        error = path + ": cannot open: " + describeErrno();
        return false;
    }
    struct stat st {};
    std::string why;
    if (::fstat(fd, &st) != 0) why = "cannot stat: " + describeErrno();
    else if (S_ISDIR(st.st_mode)) why = "is a folder, not a file";
    else if (!S_ISREG(st.st_mode)) why = std::string("it is ") + entryKind(st) + ", not a regular file";
    else if (static_cast<std::uintmax_t>(st.st_size) > maxBytes) why = "file larger than the limit of " + std::to_string(maxBytes) + " bytes";
    const bool ok = why.empty() && readAtMost(fd, maxBytes, contents, why);
    ::close(fd);
    if (!ok) error = path + ": " + why;
    return ok;
}

bool readOwnRegularFile(const std::string& path, std::string& contents, std::string& error, std::size_t maxBytes, bool* missing) {
    if (missing) *missing = false;
    // O_NOFOLLOW: a link at the name fails with ELOOP instead of being followed. O_NONBLOCK: opening a
    // FIFO with no writer returns at once (a blocking open would wait forever for one).
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        const int e = errno;
        if (e == ENOENT && missing) *missing = true;
        error = path + ": " + (e == ELOOP ? std::string("it is a symbolic link; not followed") : "cannot open: " + std::string(std::strerror(e)));
        return false;
    }
    std::string why = ownRegularFileRefusal(fd, maxBytes);
    const bool ok = why.empty() && readAtMost(fd, maxBytes, contents, why);
    ::close(fd);
    if (!ok) {
        contents.clear();
        error = path + ": " + why;
    }
    return ok;
}

}  // namespace relevo
