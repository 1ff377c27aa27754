// An on-disk cache of linked program binaries (glGetProgramBinary / glProgramBinary), keyed by the
// full sources and the driver, so a program compiled once is loaded in later runs instead of compiled.
#pragma once

#include "app/gl/program.h"
#include "core/result.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace relevo::gl {

using Sha256Digest = std::array<std::uint8_t, 32>;

// SHA-256 (FIPS 180-4) of bytes, and its lower-case hex form.
Sha256Digest sha256(std::string_view bytes);
std::string toHex(const Sha256Digest& digest);

// SHA-256 over every stage (a stage tag and the length before each stage's text, so moving text
// between stages changes it) and the total number of source bytes: the sources' part of a disk key.
Sha256Digest hashSourcesStrong(const ProgramSources& sources);
std::uint64_t sourceBytes(const ProgramSources& sources);

// "GL_VENDOR\nGL_RENDERER\nGL_VERSION" of the current context: the driver's part of a disk key.
std::string currentDriverIdentity();

// One cache file, decoded. The layout (little-endian):
//   0  "RLVPBIN\0"       8 bytes of magic
//   8  u32 version        kProgramBinaryFileVersion
//  12  u32 format         the binary format glGetProgramBinary returned
//  16  u64 payload length
//  24  u64 source length  sourceBytes() of the sources it was linked from
//  32  u8[32]             hashSourcesStrong() of those sources
//  64  u8[32]             SHA-256 of the payload
//  96  u32 driver length  (at most 4096)
// 100  driver bytes       currentDriverIdentity() when it was written
//      payload            exactly payload length bytes; nothing may follow
struct ProgramBinaryFile {
    std::uint32_t format = 0;
    std::string driver;
    Sha256Digest sourceHash{};
    std::uint64_t sourceLength = 0;
    std::string payload;
};

inline constexpr std::uint32_t kProgramBinaryFileVersion = 1;

std::string encodeProgramBinaryFile(const ProgramBinaryFile& file);
// A Schema error when bytes are not a complete, intact file of this version (bad magic, version,
// lengths, trailing bytes, payload checksum).
Result<ProgramBinaryFile> decodeProgramBinaryFile(std::string_view bytes);

struct ProgramBinaryCacheOptions {
    // The folder of the cache files (made when missing).
    std::string directory;
    // The folder is kept under this many bytes of cache files: after each store the least recently
    // used files (oldest modification time; a load refreshes it) are removed until it fits.
    std::uint64_t maxTotalBytes = 256ull << 20;
    // Files larger than this are neither written nor read.
    std::uint64_t maxFileBytes = 32ull << 20;
    // For tests: used instead of currentDriverIdentity() in keys (empty: the current context's).
    std::string driverOverride;
};

// Every call needs a current context. Failures of any kind (no folder, unreadable, corrupt or stale
// files, a driver that rejects a binary, a full disk) are never errors: load() misses and store() does
// nothing, so the caller compiles as if there were no cache. Thread-compatible per object: each
// ProgramCache holds its own; several objects and processes may share a folder (writes are atomic
// renames, a file removed under a reader is just a miss).
class ProgramBinaryCache {
public:
    // The cache (never null), or a FileIo error when the folder cannot be made.
    static Result<std::shared_ptr<ProgramBinaryCache>> open(ProgramBinaryCacheOptions options);

    // The folder the environment names: RELEVO_PROGRAM_CACHE (a folder, or "off" to disable), else
    // $XDG_CACHE_HOME/relevo/programs (an absolute XDG_CACHE_HOME), else $HOME/.cache/relevo/programs;
    // empty when off or when none is set.
    static std::string directoryFromEnvironment();
    // open() on directoryFromEnvironment() with default bounds; null when off or not possible.
    // Reads the environment on every call, so a test's setenv takes effect for caches made after it.
    static std::shared_ptr<ProgramBinaryCache> fromEnvironment();

    // Whether the current context can save and load binaries (GL_NUM_PROGRAM_BINARY_FORMATS > 0; Mesa
    // reports 0 when its own shader cache is off, e.g. MESA_SHADER_CACHE_DISABLE=true).
    static bool supported();

    // The linked program stored for sources, or null: no file, a file that is truncated, corrupt, of
    // another version, driver or binary format, for other sources, larger than maxFileBytes, or one the
    // driver rejects (GL_LINK_STATUS false after glProgramBinary).
    std::shared_ptr<LinkedProgram> load(const ProgramSources& sources);
    // Stores program's binary for sources (atomically, core/atomic_file.h), then trims the folder.
    // program should have been linked with GL_PROGRAM_BINARY_RETRIEVABLE_HINT (compileProgram's option).
    bool store(const ProgramSources& sources, const LinkedProgram& program);

    // The file that holds sources' binary for the current driver (or driverOverride).
    std::string pathFor(const ProgramSources& sources) const;
    const std::string& directory() const { return options_.directory; }
    const ProgramBinaryCacheOptions& options() const { return options_; }

    // Counters, for tests and measurements.
    std::size_t loads() const { return loads_; }        // binaries loaded and accepted by the driver
    std::size_t misses() const { return misses_; }      // no file
    std::size_t rejected() const { return rejected_; }  // a file that was there but could not be used
    std::size_t stores() const { return stores_; }      // files written
    // Why the last rejected file was rejected ("" before any).
    std::string lastRejection() const;

    // Removes the least recently used cache files until the folder holds at most maxTotalBytes of them
    // (and leftover temporary files of interrupted writes older than a minute). Other files are kept.
    void trim();

private:
    explicit ProgramBinaryCache(ProgramBinaryCacheOptions options) : options_(std::move(options)) {}
    std::string driver() const;
    std::string pathFor(const ProgramSources& sources, const std::string& driver) const;
    void reject(std::string why);

    ProgramBinaryCacheOptions options_;
    std::atomic<std::size_t> loads_{0}, misses_{0}, rejected_{0}, stores_{0};
    mutable std::mutex mutex_;  // guards lastRejection_
    std::string lastRejection_;
};

}  // namespace relevo::gl
