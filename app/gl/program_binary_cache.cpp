// The on-disk program binary cache: keys, the file format, load (glProgramBinary), store and trimming.
#include "app/gl/program_binary_cache.h"

#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace relevo::gl {

namespace {

// [SECTION] SHA-256 (FIPS 180-4)
class Sha256 {
public:
    void update(const void* data, std::size_t n) {
        const auto* p = static_cast<const std::uint8_t*>(data);
        total_ += n;
        while (n > 0) {
            const std::size_t take = std::min(n, buffer_.size() - used_);
            std::memcpy(buffer_.data() + used_, p, take);
            used_ += take;
            p += take;
            n -= take;
            if (used_ == buffer_.size()) {
                block(buffer_.data());
                used_ = 0;
            }
        }
    }
    void update(std::string_view s) { update(s.data(), s.size()); }
    void updateU64(std::uint64_t v) {
        std::uint8_t b[8];
        for (int i = 0; i < 8; ++i) b[i] = static_cast<std::uint8_t>(v >> (8 * i));
        update(b, sizeof b);
    }

    Sha256Digest finish() {
        const std::uint64_t bits = total_ * 8;
        const std::uint8_t one = 0x80;
        update(&one, 1);
        const std::uint8_t zero = 0;
        while (used_ != 56) update(&zero, 1);
        std::uint8_t length[8];
        for (int i = 0; i < 8; ++i) length[i] = static_cast<std::uint8_t>(bits >> (56 - 8 * i));
        update(length, sizeof length);
        Sha256Digest digest{};
        for (std::size_t i = 0; i < 8; ++i)
            for (std::size_t j = 0; j < 4; ++j) digest[4 * i + j] = static_cast<std::uint8_t>(h_[i] >> (24 - 8 * j));
        return digest;
    }

private:
    static std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

    void block(const std::uint8_t* p) {
        static constexpr std::uint32_t k[64] = {
            0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
            0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
            0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
            0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
            0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
            0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
            0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
            0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};
        std::uint32_t w[64];
        for (int i = 0; i < 16; ++i)
            w[i] = static_cast<std::uint32_t>(p[4 * i]) << 24 | static_cast<std::uint32_t>(p[4 * i + 1]) << 16 |
                   static_cast<std::uint32_t>(p[4 * i + 2]) << 8 | static_cast<std::uint32_t>(p[4 * i + 3]);
        for (int i = 16; i < 64; ++i) {
            const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
            const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
            w[i] = w[i - 16] + s0 + w[i - 7] + s1;
        }
        std::uint32_t a = h_[0], b = h_[1], c = h_[2], d = h_[3], e = h_[4], f = h_[5], g = h_[6], h = h_[7];
        for (int i = 0; i < 64; ++i) {
            const std::uint32_t t1 = h + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + k[i] + w[i];
            const std::uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
            h = g;
            g = f;
            f = e;
            e = d + t1;
            d = c;
            c = b;
            b = a;
            a = t1 + t2;
        }
        h_[0] += a;
        h_[1] += b;
        h_[2] += c;
        h_[3] += d;
        h_[4] += e;
        h_[5] += f;
        h_[6] += g;
        h_[7] += h;
    }

    std::uint32_t h_[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
    std::array<std::uint8_t, 64> buffer_{};
    std::size_t used_ = 0;
    std::uint64_t total_ = 0;
};

constexpr Stage kStages[] = {Stage::Vertex,   Stage::TessControl, Stage::TessEvaluation,
                             Stage::Geometry, Stage::Fragment,    Stage::Compute};

// [SECTION] File format
constexpr char kMagic[8] = {'R', 'L', 'V', 'P', 'B', 'I', 'N', '\0'};
constexpr std::size_t kFixedHeaderBytes = 100;
constexpr std::uint32_t kMaxDriverBytes = 4096;

void putU32(std::string& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>(static_cast<std::uint8_t>(v >> (8 * i))));
}
void putU64(std::string& out, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>(static_cast<std::uint8_t>(v >> (8 * i))));
}
std::uint64_t getLE(std::string_view bytes, std::size_t at, int n) {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) {
        const auto byte = static_cast<std::uint8_t>(bytes[at + static_cast<std::size_t>(i)]);
        v |= static_cast<std::uint64_t>(byte) << (8 * i);
    }
    return v;
}

bool isCacheFileName(const std::string& name) {
    if (name.size() != 64 + 4 || name.compare(64, 4, ".bin") != 0) return false;
    return std::all_of(name.begin(), name.begin() + 64,
                       [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

// writeFileAtomically's temporary files: ".<target>.tmp-XXXXXX".
bool isTemporaryFileName(const std::string& name) {
    return name.size() == 1 + 68 + 5 + 6 && name[0] == '.' && isCacheFileName(name.substr(1, 68)) &&
           name.compare(69, 5, ".tmp-") == 0;
}

std::string lowerCase(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

Sha256Digest sha256(std::string_view bytes) {
    Sha256 h;
    h.update(bytes);
    return h.finish();
}

std::string toHex(const Sha256Digest& digest) {
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string hex;
    hex.reserve(2 * digest.size());
    for (std::uint8_t b : digest) {
        hex.push_back(kDigits[b >> 4]);
        hex.push_back(kDigits[b & 15]);
    }
    return hex;
}

Sha256Digest hashSourcesStrong(const ProgramSources& sources) {
    Sha256 h;
    for (Stage s : kStages) {
        const std::string& text = sources.source(s);
        const auto tag = static_cast<std::uint8_t>(static_cast<int>(s) + 1);
        h.update(&tag, 1);
        h.updateU64(text.size());
        h.update(text);
    }
    return h.finish();
}

std::uint64_t sourceBytes(const ProgramSources& sources) {
    std::uint64_t n = 0;
    for (Stage s : kStages) n += sources.source(s).size();
    return n;
}

std::string currentDriverIdentity() {
    auto text = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "");
    };
    return text(GL_VENDOR) + "\n" + text(GL_RENDERER) + "\n" + text(GL_VERSION);
}

std::string encodeProgramBinaryFile(const ProgramBinaryFile& file) {
    std::string out;
    out.reserve(kFixedHeaderBytes + file.driver.size() + file.payload.size());
    out.append(kMagic, sizeof kMagic);
    putU32(out, kProgramBinaryFileVersion);
    putU32(out, file.format);
    putU64(out, file.payload.size());
    putU64(out, file.sourceLength);
    out.append(reinterpret_cast<const char*>(file.sourceHash.data()), file.sourceHash.size());
    const Sha256Digest payloadHash = sha256(file.payload);
    out.append(reinterpret_cast<const char*>(payloadHash.data()), payloadHash.size());
    putU32(out, static_cast<std::uint32_t>(file.driver.size()));
    out += file.driver;
    out += file.payload;
    return out;
}

Result<ProgramBinaryFile> decodeProgramBinaryFile(std::string_view bytes) {
    const auto broken = [](std::string why) { return Diagnostic::error(ErrorCode::Schema, std::move(why)); };
    if (bytes.size() < kFixedHeaderBytes)
        return broken("truncated header (" + std::to_string(bytes.size()) + " bytes)");
    if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
        return broken("not a program binary cache file (bad magic)");
    if (const std::uint64_t version = getLE(bytes, 8, 4); version != kProgramBinaryFileVersion)
        return broken("file version " + std::to_string(version) + ", expected " + std::to_string(kProgramBinaryFileVersion));
    ProgramBinaryFile file;
    file.format = static_cast<std::uint32_t>(getLE(bytes, 12, 4));
    const std::uint64_t payloadLength = getLE(bytes, 16, 8);
    file.sourceLength = getLE(bytes, 24, 8);
    std::memcpy(file.sourceHash.data(), bytes.data() + 32, file.sourceHash.size());
    Sha256Digest payloadHash{};
    std::memcpy(payloadHash.data(), bytes.data() + 64, payloadHash.size());
    const std::uint64_t driverLength = getLE(bytes, 96, 4);
    if (driverLength > kMaxDriverBytes)
        return broken("driver text of " + std::to_string(driverLength) + " bytes");
    const std::uint64_t rest = bytes.size() - kFixedHeaderBytes;
    if (driverLength > rest || payloadLength != rest - driverLength)
        return broken("length mismatch: " + std::to_string(bytes.size()) + " bytes for a payload of " + std::to_string(payloadLength));
    file.driver.assign(bytes.substr(kFixedHeaderBytes, driverLength));
    file.payload.assign(bytes.substr(kFixedHeaderBytes + driverLength));
    if (sha256(file.payload) != payloadHash)
        return broken("payload checksum mismatch");
    return file;
}

// [SECTION] The cache
Result<std::shared_ptr<ProgramBinaryCache>> ProgramBinaryCache::open(ProgramBinaryCacheOptions options) {
    auto fail = [](std::string text) { return Diagnostic::error(ErrorCode::FileIo, std::move(text)); };
    if (options.directory.empty()) return fail("no program cache folder");
    std::error_code ec;
    std::filesystem::create_directories(options.directory, ec);
    if (!std::filesystem::is_directory(options.directory, ec))
        return fail("cannot make the program cache folder '" + options.directory + "'" + (ec ? ": " + ec.message() : ""));
    return std::shared_ptr<ProgramBinaryCache>(new ProgramBinaryCache(std::move(options)));
}

std::string ProgramBinaryCache::directoryFromEnvironment() {
    if (const char* env = std::getenv("RELEVO_PROGRAM_CACHE"); env && *env)
        return lowerCase(env) == "off" ? std::string() : std::string(env);
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && xdg[0] == '/')  // relative ones are invalid (XDG spec)
        return (std::filesystem::path(xdg) / "relevo" / "programs").string();
    if (const char* home = std::getenv("HOME"); home && *home)
        return (std::filesystem::path(home) / ".cache" / "relevo" / "programs").string();
    return {};
}

std::shared_ptr<ProgramBinaryCache> ProgramBinaryCache::fromEnvironment() {
    ProgramBinaryCacheOptions options;
    options.directory = directoryFromEnvironment();
    if (options.directory.empty()) return nullptr;
    return open(std::move(options)).toOptional().value_or(nullptr);
}

bool ProgramBinaryCache::supported() {
    GLint formats = 0;
    glGetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &formats);
    return formats > 0;
}

std::string ProgramBinaryCache::driver() const {
    return options_.driverOverride.empty() ? currentDriverIdentity() : options_.driverOverride;
}

std::string ProgramBinaryCache::pathFor(const ProgramSources& sources) const { return pathFor(sources, driver()); }

std::string ProgramBinaryCache::pathFor(const ProgramSources& sources, const std::string& driverText) const {
    // The file name hashes the whole key: the driver text and the sources' strong hash.
    const Sha256Digest sourceHash = hashSourcesStrong(sources);
    Sha256 h;
    h.update(driverText);
    const std::uint8_t separator = 0;
    h.update(&separator, 1);
    h.update(sourceHash.data(), sourceHash.size());
    return (std::filesystem::path(options_.directory) / (toHex(h.finish()) + ".bin")).string();
}

std::string ProgramBinaryCache::lastRejection() const {
    std::lock_guard lock(mutex_);
    return lastRejection_;
}

void ProgramBinaryCache::reject(std::string why) {
    ++rejected_;
    std::lock_guard lock(mutex_);
    lastRejection_ = std::move(why);
}

std::shared_ptr<LinkedProgram> ProgramBinaryCache::load(const ProgramSources& sources) {
    if (!supported()) return nullptr;
    const std::string driverText = driver();
    const std::string path = pathFor(sources, driverText);
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) {
        if (errno == ENOENT) ++misses_;
        else reject(path + ": " + std::strerror(errno));
        return nullptr;
    }
    // Never a link or a FIFO planted in the folder: reading those could block or leave the folder.
    if (!S_ISREG(st.st_mode)) {
        reject(path + ": not a regular file");
        return nullptr;
    }
    if (static_cast<std::uint64_t>(st.st_size) > options_.maxFileBytes) {
        reject(path + ": larger than " + std::to_string(options_.maxFileBytes) + " bytes");
        return nullptr;
    }
    const Result<std::string> bytes = readFile(path, static_cast<std::size_t>(options_.maxFileBytes));
    if (!bytes) {
        reject(locatedMessage(bytes.error()));
        return nullptr;
    }
    Result<ProgramBinaryFile> file = decodeProgramBinaryFile(*bytes);
    if (!file) {
        reject(path + ": " + file.error().message);
        return nullptr;
    }
    if (file->driver != driverText) {
        reject(path + ": written by another driver");
        return nullptr;
    }
    if (file->sourceLength != sourceBytes(sources) || file->sourceHash != hashSourcesStrong(sources)) {
        reject(path + ": written for other sources");
        return nullptr;
    }
    if (file->payload.empty() || file->payload.size() > static_cast<std::size_t>(INT_MAX)) {
        reject(path + ": payload of " + std::to_string(file->payload.size()) + " bytes");
        return nullptr;
    }
    GLint count = 0;
    glGetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &count);
    std::vector<GLint> formats(static_cast<std::size_t>(std::max(count, 0)));
    if (!formats.empty()) glGetIntegerv(GL_PROGRAM_BINARY_FORMATS, formats.data());
    if (std::find(formats.begin(), formats.end(), static_cast<GLint>(file->format)) == formats.end()) {
        reject(path + ": binary format " + std::to_string(file->format) + " is not one this driver loads");
        return nullptr;
    }
    Program program = Program::create();
    if (!program) {
        reject("glCreateProgram failed");
        return nullptr;
    }
    glProgramBinary(program.id(), static_cast<GLenum>(file->format), file->payload.data(),
                    static_cast<GLsizei>(file->payload.size()));
    GLint linked = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
    if (linked != GL_TRUE) {
        reject(path + ": the driver rejected the binary");
        return nullptr;
    }
    // Recently used files survive trim() longest.
    ::utimensat(AT_FDCWD, path.c_str(), nullptr, 0);
    ++loads_;
    return std::make_shared<LinkedProgram>(std::move(program));
}

bool ProgramBinaryCache::store(const ProgramSources& sources, const LinkedProgram& program) {
    if (!supported()) return false;
    GLint length = 0;
    glGetProgramiv(program.id(), GL_PROGRAM_BINARY_LENGTH, &length);
    if (length <= 0 || static_cast<std::uint64_t>(length) > options_.maxFileBytes) return false;
    ProgramBinaryFile file;
    file.payload.resize(static_cast<std::size_t>(length));
    GLsizei written = 0;
    GLenum format = 0;
    glGetProgramBinary(program.id(), length, &written, &format, file.payload.data());
    if (written <= 0) return false;
    file.payload.resize(static_cast<std::size_t>(written));
    file.format = format;
    file.driver = driver();
    file.sourceHash = hashSourcesStrong(sources);
    file.sourceLength = sourceBytes(sources);
    const std::string bytes = encodeProgramBinaryFile(file);
    if (bytes.size() > options_.maxFileBytes) return false;
    std::error_code ec;
    std::filesystem::create_directories(options_.directory, ec);  // it may have been removed since open()
    if (!writeFileAtomically(pathFor(sources, file.driver), bytes)) return false;
    ++stores_;
    trim();
    return true;
}

void ProgramBinaryCache::trim() {
    namespace fs = std::filesystem;
    struct CacheFile {
        fs::path path;
        std::uint64_t size;
        fs::file_time_type used;
    };
    std::vector<CacheFile> files;
    std::uint64_t total = 0;
    const auto now = fs::file_time_type::clock::now();
    std::error_code ec;
    for (fs::directory_iterator it(options_.directory, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const bool cacheFile = isCacheFileName(name), temporary = !cacheFile && isTemporaryFileName(name);
        if (!cacheFile && !temporary) continue;  // never someone else's file
        std::error_code e;
        if (!it->is_regular_file(e) || it->is_symlink(e)) continue;
        const std::uint64_t size = it->file_size(e);
        if (e) continue;
        const fs::file_time_type used = it->last_write_time(e);
        if (e) continue;
        if (temporary) {
            // A write interrupted by a crash; a write in progress is far younger than a minute.
            if (now - used > std::chrono::minutes(1)) fs::remove(it->path(), e);
            continue;
        }
        files.push_back({it->path(), size, used});
        total += size;
    }
    if (total <= options_.maxTotalBytes) return;
    std::sort(files.begin(), files.end(), [](const CacheFile& a, const CacheFile& b) { return a.used < b.used; });
    for (const CacheFile& f : files) {
        if (total <= options_.maxTotalBytes) break;
        std::error_code e;
        if (fs::remove(f.path, e) || !e) total -= f.size;  // gone either way (another process may have removed it)
    }
}

}  // namespace relevo::gl
