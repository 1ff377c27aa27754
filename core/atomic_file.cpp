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

Status replaceRefusal(const std::string& path, const AtomicWriteOptions& options) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) {
        if (errno == ENOENT) return {};
        return Diagnostic::error(ErrorCode::FileIo, "cannot save '" + path + "': " + describeErrno());
    }
    const std::string prefix = "cannot save '" + path + "': it is ";
    const auto refused = [](std::string message) { return Diagnostic::error(ErrorCode::WriteRefused, std::move(message)); };
    // A rename cannot replace a folder, and replacing a device node (/dev/null as root) breaks the system.
    if (S_ISDIR(st.st_mode) || S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) || S_ISSOCK(st.st_mode))
        return refused(prefix + entryKind(st) + ", not a regular file");
    if (options.force) return {};
    if (!S_ISREG(st.st_mode))
        return refused(prefix + entryKind(st) + ", not a regular file; refusing to replace it (--force replaces it with a regular file)");
    if (isReadOnly(path, st)) return refused(prefix + "read-only; refusing to replace it (--force replaces it)");
    return {};
}

Status writeFileAtomically(const std::string& path, std::string_view contents, const AtomicWriteHooks& hooks,
                           const AtomicWriteOptions& options) {
    if (Status refusal = replaceRefusal(path, options); !refusal) return refusal;
    const auto failed = [](std::string message) { return Diagnostic::error(ErrorCode::FileIo, std::move(message)); };
    const std::filesystem::path target(path);
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    TempFile temp;
    std::string pattern = (folder / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
    temp.fd = ::mkstemp(pattern.data());
    if (temp.fd < 0)
        return failed("cannot save '" + path + "': cannot create a temporary file in '" + folder.string() + "': " + describeErrno());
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
        if (n <= 0) return failed("cannot save '" + path + "': write failed: " + (n < 0 ? describeErrno() : "no space written"));
        data += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::fsync(temp.fd) != 0) return failed("cannot save '" + path + "': flush to disk failed: " + describeErrno());
    if (::close(temp.fd) != 0) {
        temp.fd = -1;
        return failed("cannot save '" + path + "': " + describeErrno());
    }
    temp.fd = -1;

    if (hooks.beforeRename) hooks.beforeRename();

    if (::rename(temp.path.c_str(), path.c_str()) != 0) return failed("cannot save '" + path + "': rename failed: " + describeErrno());
    temp.path.clear();  // it is the target now
    // Make the rename itself durable.
    if (int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY); dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
    return {};
}

namespace {

// Why the open file fd may not be read as one of this user's own small files (ok when it may).
Status ownRegularFileRefusal(int fd, std::size_t maxBytes) {
    struct stat st {};
    if (::fstat(fd, &st) != 0) return Diagnostic::error(ErrorCode::FileIo, "cannot stat: " + describeErrno());
    if (!S_ISREG(st.st_mode))
        return Diagnostic::error(ErrorCode::NotRegularFile, std::string("it is ") + entryKind(st) + ", not a regular file");
    if (st.st_uid != ::geteuid())
        return Diagnostic::error(ErrorCode::NotRegularFile, "owned by user " + std::to_string(st.st_uid) + ", not by this user (" +
                                                                std::to_string(::geteuid()) + ")");
    if (static_cast<std::uintmax_t>(st.st_size) > maxBytes)
        return Diagnostic::error(ErrorCode::FileTooLarge, "file larger than the limit of " + std::to_string(maxBytes) + " bytes");
    return {};
}

// Reads fd to its end, failing once more than maxBytes arrive (the file may grow after fstat).
Result<std::string> readAtMost(int fd, std::size_t maxBytes) {
    std::string contents;
    char buffer[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return Diagnostic::error(ErrorCode::FileIo, "read failed: " + describeErrno());
        if (n == 0) return contents;
        contents.append(buffer, static_cast<std::size_t>(n));
        if (contents.size() > maxBytes)
            return Diagnostic::error(ErrorCode::FileTooLarge, "file larger than the limit of " + std::to_string(maxBytes) + " bytes");
    }
}

// What a failed open(2) of path means, errno e: FileMissing for ENOENT.
Diagnostic openFailure(int e, std::string message) {
    return Diagnostic::error(e == ENOENT ? ErrorCode::FileMissing : ErrorCode::FileIo, std::move(message));
}

// The contents read from fd (closed here), or the refusal, with path as the error's file.
Result<std::string> readOpened(int fd, Status refusal, std::size_t maxBytes, const std::string& path) {
    Result<std::string> read = refusal ? readAtMost(fd, maxBytes) : Result<std::string>(std::move(refusal).error());
    ::close(fd);
    if (!read) return std::move(read).error().inFile(path);
    return read;
}

}  // namespace

Result<std::string> readFile(const std::string& path, std::size_t maxBytes) {
    // O_NONBLOCK: opening a FIFO with no writer returns at once (a blocking open waits forever); FIFOs
    // and devices are then refused before any read, like folders.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        const int e = errno;
        return openFailure(e, "cannot open: " + std::string(std::strerror(e))).inFile(path);
    }
    struct stat st {};
    Status refusal;
    if (::fstat(fd, &st) != 0) refusal = Diagnostic::error(ErrorCode::FileIo, "cannot stat: " + describeErrno());
    else if (S_ISDIR(st.st_mode)) refusal = Diagnostic::error(ErrorCode::NotRegularFile, "is a folder, not a file");
    else if (!S_ISREG(st.st_mode))
        refusal = Diagnostic::error(ErrorCode::NotRegularFile, std::string("it is ") + entryKind(st) + ", not a regular file");
    else if (static_cast<std::uintmax_t>(st.st_size) > maxBytes)
        refusal = Diagnostic::error(ErrorCode::FileTooLarge, "file larger than the limit of " + std::to_string(maxBytes) + " bytes");
    return readOpened(fd, std::move(refusal), maxBytes, path);
}

Result<std::string> readOwnRegularFile(const std::string& path, std::size_t maxBytes) {
    // O_NOFOLLOW: a link at the name fails with ELOOP instead of being followed. O_NONBLOCK: opening a
    // FIFO with no writer returns at once (a blocking open would wait forever for one).
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        const int e = errno;
        if (e == ELOOP) return Diagnostic::error(ErrorCode::NotRegularFile, "it is a symbolic link; not followed").inFile(path);
        return openFailure(e, "cannot open: " + std::string(std::strerror(e))).inFile(path);
    }
    return readOpened(fd, ownRegularFileRefusal(fd, maxBytes), maxBytes, path);
}

}  // namespace relevo
