// Issue #13 item 4, caches: ProgramCache is a bounded LRU that compares full sources (a hash collision
// never returns another program), and the program binary cache on disk (app/gl/program_binary_cache.h)
// serves a second cache without compiling, detects truncated, corrupt, stale and foreign files (and
// rewrites them), stays within its size bound, and RELEVO_PROGRAM_CACHE chooses its folder or turns it
// off. Every test points the disk cache at a fresh temporary folder, never the user's home.
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <optional>

#include "app/gl/program_binary_cache.h"
#include "render_test_support.h"
#include "tests/support/status.h"

namespace relevo::render_test {
namespace {

using gl::LinkedProgram;
using gl::ProgramBinaryCache;
using gl::ProgramBinaryCacheOptions;
using gl::ProgramCache;
using gl::ProgramResult;
using gl::ProgramSources;

// Sources that fail before any driver call (no vertex stage), distinct per i: LRU tests without GL.
ProgramSources failing(int i) {
    ProgramSources s;
    s.fragment = "// failing " + std::to_string(i) + "\n";
    return s;
}

// A compute program that writes value into the first uint of the buffer at binding 0.
ProgramSources writer(unsigned value) {
    ProgramSources s;
    s.compute = "#version 450\nlayout(local_size_x = 1) in;\nlayout(std430, binding = 0) buffer Out { uint v; };\n"
                "void main() { v = " +
                std::to_string(value) + "u; }\n";
    return s;
}

// Runs a writer program; returns what it wrote (0 when nothing).
unsigned run(const LinkedProgram& program) {
    gl::Buffer out = gl::Buffer::create();
    const GLuint zero = 0;
    glNamedBufferStorage(out.id(), sizeof(GLuint), &zero, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, out.id());
    program.use();
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    GLuint value = 0;
    glGetNamedBufferSubData(out.id(), 0, sizeof(GLuint), &value);
    glUseProgram(0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
    return value;
}

std::uint64_t constantHash(const ProgramSources&) { return 7; }

// Sets (or with nullopt unsets) an environment variable for a scope.
class ScopedEnv {
public:
    ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
        if (const char* old = std::getenv(name)) previous_ = old;
        if (value) ::setenv(name, value->c_str(), 1);
        else ::unsetenv(name);
    }
    ~ScopedEnv() {
        if (previous_) ::setenv(name_, previous_->c_str(), 1);
        else ::unsetenv(name_);
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    const char* name_;
    std::optional<std::string> previous_;
};

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeAll(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::shared_ptr<ProgramBinaryCache> openCache(const std::filesystem::path& dir, ProgramBinaryCacheOptions options = {}) {
    options.directory = dir.string();
    auto cache = ProgramBinaryCache::open(options);
    EXPECT_TRUE(cache) << cache.error().message;
    return std::move(cache).toOptional().value_or(nullptr);
}

// [SECTION] The in-memory LRU
TEST(ProgramCacheLru, EvictsTheLeastRecentlyUsedEntry) {
    ProgramCache cache(3, nullptr);
    EXPECT_EQ(cache.capacity(), 3u);
    for (int i : {0, 1, 2}) EXPECT_FALSE(cache.get(failing(i)).ok());
    cache.get(failing(0));  // a hit: 0 is now the most recently used, 1 the least
    EXPECT_EQ(cache.compileCount(), 3u);
    cache.get(failing(3));
    EXPECT_EQ(cache.size(), 3u);
    EXPECT_EQ(cache.evictions(), 1u);
    EXPECT_EQ(cache.find(failing(1)), nullptr);
    EXPECT_NE(cache.find(failing(0)), nullptr);
    EXPECT_NE(cache.find(failing(2)), nullptr);
    EXPECT_NE(cache.find(failing(3)), nullptr);
    // Order now (most recent first): 3, 0, 2. find() does not touch it, so 2 goes next.
    ASSERT_NE(cache.find(failing(2)), nullptr);
    cache.get(failing(1));
    EXPECT_EQ(cache.compileCount(), 5u);  // 1 was evicted, so it compiles again
    EXPECT_EQ(cache.find(failing(2)), nullptr);
    // 1, 3, 0: a hit on 0 makes 3 the least recently used.
    cache.get(failing(0));
    cache.get(failing(4));
    EXPECT_EQ(cache.find(failing(3)), nullptr);
    EXPECT_NE(cache.find(failing(0)), nullptr);
    EXPECT_NE(cache.find(failing(1)), nullptr);
    EXPECT_EQ(cache.size(), 3u);
    EXPECT_EQ(cache.evictions(), 3u);
}

TEST(ProgramCacheLru, BoundIsConfigurable) {
    ProgramCache cache(ProgramCache::kDefaultCapacity, nullptr);
    EXPECT_EQ(cache.capacity(), 64u);
    for (int i = 0; i < 64; ++i) cache.get(failing(i));
    EXPECT_EQ(cache.size(), 64u);
    EXPECT_EQ(cache.evictions(), 0u);
    cache.get(failing(64));
    EXPECT_EQ(cache.size(), 64u);
    EXPECT_EQ(cache.find(failing(0)), nullptr);
    // Lowering the bound keeps the most recently used entries.
    cache.setCapacity(2);
    EXPECT_EQ(cache.size(), 2u);
    EXPECT_NE(cache.find(failing(64)), nullptr);
    EXPECT_NE(cache.find(failing(63)), nullptr);
    EXPECT_EQ(cache.find(failing(62)), nullptr);
    cache.setCapacity(0);  // taken as 1
    EXPECT_EQ(cache.capacity(), 1u);
    EXPECT_EQ(cache.size(), 1u);
    const ProgramResult& only = cache.get(failing(64));
    EXPECT_EQ(&only, cache.find(failing(64)));
    EXPECT_TRUE(cache.erase(failing(64)));
    EXPECT_EQ(cache.size(), 0u);
    EXPECT_FALSE(cache.erase(failing(64)));
}

using ProgramCacheTest = RenderTest;

// A user holding the shared_ptr keeps an evicted program alive and working.
TEST_F(ProgramCacheTest, EvictedProgramLivesWhileHeld) {
    ProgramCache cache(1, nullptr);
    const std::shared_ptr<LinkedProgram> held = cache.get(writer(11)).program;
    ASSERT_NE(held, nullptr);
    ASSERT_TRUE(cache.get(writer(12)).ok());
    EXPECT_EQ(cache.find(writer(11)), nullptr);
    EXPECT_EQ(run(*held), 11u);
    EXPECT_EQ(run(*cache.get(writer(12)).program), 12u);
}

// [SECTION] Collisions
// Every source hashes to one bucket: the cache still tells them apart by their text.
TEST_F(ProgramCacheTest, HashCollisionReturnsTheRightProgram) {
    ProgramCache cache(ProgramCache::kDefaultCapacity, nullptr);
    cache.setHashFunctionForTesting(&constantHash);
    const ProgramResult& a = cache.get(writer(1));
    ASSERT_TRUE(a.ok()) << a.errorText();
    const std::shared_ptr<LinkedProgram> first = a.program;
    const ProgramResult& b = cache.get(writer(2));
    ASSERT_TRUE(b.ok()) << b.errorText();
    EXPECT_NE(b.program, first);
    EXPECT_EQ(cache.compileCount(), 2u);
    EXPECT_EQ(run(*cache.get(writer(1)).program), 1u);
    EXPECT_EQ(run(*cache.get(writer(2)).program), 2u);
    EXPECT_EQ(cache.get(writer(1)).program, first);
    EXPECT_EQ(cache.compileCount(), 2u);
    // A failure in the same bucket is its own entry too.
    EXPECT_FALSE(cache.get(failing(0)).ok());
    EXPECT_TRUE(cache.get(writer(2)).ok());
    // Erasing one entry of the bucket leaves the others.
    EXPECT_TRUE(cache.erase(writer(1)));
    EXPECT_EQ(cache.find(writer(1)), nullptr);
    ASSERT_NE(cache.find(writer(2)), nullptr);
    EXPECT_EQ(run(*cache.find(writer(2))->program), 2u);
    // Evicting within the bucket removes exactly the least recently used entry.
    cache.setCapacity(1);
    EXPECT_EQ(cache.find(failing(0)), nullptr);
    EXPECT_NE(cache.find(writer(2)), nullptr);
    // Back to the real hash: the entries are re-indexed.
    cache.setHashFunctionForTesting(nullptr);
    EXPECT_NE(cache.find(writer(2)), nullptr);
    EXPECT_EQ(cache.compileCount(), 3u);
}

// [SECTION] The disk cache
// Mesa offers no binary formats with its own shader cache off (MESA_SHADER_CACHE_DISABLE=true);
// anywhere else (CI's llvmpipe included) a driver without them is a failure, not a skip.
#define REQUIRE_PROGRAM_BINARIES()                                                                              \
    do {                                                                                                        \
        if (!ProgramBinaryCache::supported()) {                                                                 \
            const char* off = std::getenv("MESA_SHADER_CACHE_DISABLE");                                         \
            if (off && std::string(off) != "false" && std::string(off) != "0")                                 \
                GTEST_SKIP() << "MESA_SHADER_CACHE_DISABLE is set: Mesa offers no program binary formats";      \
            FAIL() << "the driver offers no program binary formats (GL_NUM_PROGRAM_BINARY_FORMATS is 0)";      \
        }                                                                                                       \
    } while (0)

TEST_F(ProgramCacheTest, SecondCacheLoadsFromDisk) {
    REQUIRE_PROGRAM_BINARIES();
    const auto dir = freshTempDir("program_cache_second");
    {
        ProgramCache cache(ProgramCache::kDefaultCapacity, openCache(dir));
        const ProgramResult& r = cache.get(writer(42));
        ASSERT_TRUE(r.ok()) << r.errorText();
        EXPECT_EQ(cache.compileCount(), 1u);
        EXPECT_EQ(cache.diskHits(), 0u);
        EXPECT_EQ(cache.diskCache()->stores(), 1u);
        EXPECT_TRUE(std::filesystem::is_regular_file(cache.diskCache()->pathFor(writer(42))));
        // Failures are not stored.
        EXPECT_FALSE(cache.get(failing(0)).ok());
        EXPECT_EQ(cache.diskCache()->stores(), 1u);
    }
    ProgramCache fresh(ProgramCache::kDefaultCapacity, openCache(dir));
    const ProgramResult& r = fresh.get(writer(42));
    ASSERT_TRUE(r.ok()) << r.errorText();
    EXPECT_EQ(fresh.diskHits(), 1u);
    EXPECT_EQ(fresh.compileCount(), 0u);
    EXPECT_EQ(run(*r.program), 42u);
    // A source it has not seen still compiles (and is stored).
    ASSERT_TRUE(fresh.get(writer(43)).ok());
    EXPECT_EQ(fresh.compileCount(), 1u);
    EXPECT_EQ(fresh.diskCache()->misses(), 1u);
}

// Each kind of damage is detected, the program compiles as if there were no file, and the file is
// rewritten so the next cache loads it again.
TEST_F(ProgramCacheTest, DamagedFilesAreIgnoredAndRewritten) {
    REQUIRE_PROGRAM_BINARIES();
    const auto dir = freshTempDir("program_cache_damaged");
    const ProgramSources sources = writer(7);
    std::string path, good;
    {
        ProgramCache cache(ProgramCache::kDefaultCapacity, openCache(dir));
        ASSERT_TRUE(cache.get(sources).ok());
        path = cache.diskCache()->pathFor(sources);
        good = readAll(path);
        ASSERT_GT(good.size(), 100u);
    }
    const Result<gl::ProgramBinaryFile> decoded = gl::decodeProgramBinaryFile(good);
    ASSERT_TRUE(decoded) << decoded.error().message;

    // Another program's file under this program's name (a key collision, or a file moved).
    std::string otherFile;
    {
        ProgramCache other(ProgramCache::kDefaultCapacity, openCache(dir));
        ASSERT_TRUE(other.get(writer(8)).ok());
        otherFile = readAll(other.diskCache()->pathFor(writer(8)));
    }
    gl::ProgramBinaryFile foreignDriver = *decoded;
    foreignDriver.driver = "Some Vendor\nSome GPU\n4.6 Some Driver";
    gl::ProgramBinaryFile garbage = *decoded;  // intact file, payload the driver cannot load
    for (char& c : garbage.payload) c = static_cast<char>(0x5a);
    gl::ProgramBinaryFile otherFormat = *decoded;
    otherFormat.format ^= 0x4000u;
    std::string flippedPayload = good, flippedHeader = good;
    flippedPayload[good.size() - 3] = static_cast<char>(flippedPayload[good.size() - 3] ^ 0x01);
    flippedHeader[40] = static_cast<char>(flippedHeader[40] ^ 0x01);  // in the sources' hash

    const struct {
        const char* name;
        std::string bytes;
        const char* reason;  // part of lastRejection()
    } cases[] = {
        {"truncated", good.substr(0, good.size() / 2), "length mismatch"},
        {"truncated header", good.substr(0, 50), "truncated header"},
        {"empty", "", "truncated header"},
        {"trailing bytes", good + "x", "length mismatch"},
        {"payload byte flipped", flippedPayload, "checksum"},
        {"key byte flipped", flippedHeader, "other sources"},
        {"another driver", gl::encodeProgramBinaryFile(foreignDriver), "another driver"},
        {"another binary format", gl::encodeProgramBinaryFile(otherFormat), "binary format"},
        {"another program", otherFile, "other sources"},
        {"rejected by the driver", gl::encodeProgramBinaryFile(garbage), "rejected"},
        {"not ours", "hello", "truncated header"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        writeAll(path, c.bytes);
        ProgramCache cache(ProgramCache::kDefaultCapacity, openCache(dir));
        const ProgramResult& r = cache.get(sources);
        ASSERT_TRUE(r.ok()) << r.errorText();
        EXPECT_EQ(cache.diskHits(), 0u);
        EXPECT_EQ(cache.compileCount(), 1u);
        EXPECT_EQ(cache.diskCache()->rejected(), 1u);
        const std::string rejection = cache.diskCache()->lastRejection();
        EXPECT_NE(rejection.find(c.reason), std::string::npos) << rejection;
        EXPECT_EQ(run(*r.program), 7u);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        // Rewritten: the next cache loads it.
        ProgramCache next(ProgramCache::kDefaultCapacity, openCache(dir));
        ASSERT_TRUE(next.get(sources).ok());
        EXPECT_EQ(next.diskHits(), 1u);
        EXPECT_EQ(next.compileCount(), 0u);
    }
}

// A file written under another driver's identity is another key: this driver never reads it.
TEST_F(ProgramCacheTest, DriverIsPartOfTheKey) {
    REQUIRE_PROGRAM_BINARIES();
    const auto dir = freshTempDir("program_cache_driver");
    ProgramBinaryCacheOptions foreign;
    foreign.driverOverride = "Some Vendor\nSome GPU\n4.6 Some Driver";
    auto other = openCache(dir, foreign);
    auto ours = openCache(dir);
    EXPECT_NE(other->pathFor(writer(5)), ours->pathFor(writer(5)));
    ProgramCache first(ProgramCache::kDefaultCapacity, other);
    ASSERT_TRUE(first.get(writer(5)).ok());
    ProgramCache second(ProgramCache::kDefaultCapacity, ours);
    ASSERT_TRUE(second.get(writer(5)).ok());
    EXPECT_EQ(second.diskHits(), 0u);
    EXPECT_EQ(second.compileCount(), 1u);
}

TEST_F(ProgramCacheTest, LargeFilesAreNotRead) {
    REQUIRE_PROGRAM_BINARIES();
    const auto dir = freshTempDir("program_cache_large");
    {
        ProgramCache cache(ProgramCache::kDefaultCapacity, openCache(dir));
        ASSERT_TRUE(cache.get(writer(3)).ok());
    }
    ProgramBinaryCacheOptions small;
    small.maxFileBytes = 64;
    ProgramCache cache(ProgramCache::kDefaultCapacity, openCache(dir, small));
    ASSERT_TRUE(cache.get(writer(3)).ok());
    EXPECT_EQ(cache.diskHits(), 0u);
    const std::string rejection = cache.diskCache()->lastRejection();
    EXPECT_NE(rejection.find("larger than"), std::string::npos) << rejection;
    EXPECT_EQ(cache.diskCache()->stores(), 0u);  // nor written
}

// The folder stays under its bound: the least recently used files go first, other files stay, and
// temporary files of interrupted writes are cleaned up.
TEST_F(ProgramCacheTest, FolderSizeIsBounded) {
    REQUIRE_PROGRAM_BINARIES();
    namespace fs = std::filesystem;
    const auto dir = freshTempDir("program_cache_bound");
    auto disk = openCache(dir);
    ProgramCache cache(ProgramCache::kDefaultCapacity, disk);
    std::vector<std::string> paths;
    std::uint64_t total = 0;
    for (unsigned v : {100u, 101u, 102u}) {
        ASSERT_TRUE(cache.get(writer(v)).ok());
        paths.push_back(disk->pathFor(writer(v)));
        total += fs::file_size(paths.back());
    }
    const auto now = fs::file_time_type::clock::now();
    // Used: 101 longest ago, then 100, then 102.
    fs::last_write_time(paths[1], now - std::chrono::hours(3));
    fs::last_write_time(paths[0], now - std::chrono::hours(2));
    fs::last_write_time(paths[2], now - std::chrono::hours(1));
    writeAll((dir / "notes.txt").string(), std::string(100000, 'n'));
    const std::string stale = (dir / ("." + fs::path(paths[0]).filename().string() + ".tmp-abc123")).string();
    writeAll(stale, "half a file");
    fs::last_write_time(stale, now - std::chrono::hours(1));

    ProgramBinaryCacheOptions bounded;
    bounded.maxTotalBytes = total - 1;  // one file must go
    openCache(dir, bounded)->trim();
    EXPECT_FALSE(fs::exists(paths[1]));
    EXPECT_TRUE(fs::exists(paths[0]));
    EXPECT_TRUE(fs::exists(paths[2]));
    EXPECT_TRUE(fs::exists(dir / "notes.txt"));
    EXPECT_FALSE(fs::exists(stale));

    // A load counts as a use: after loading 100, 102 is the oldest.
    fs::last_write_time(paths[0], now - std::chrono::hours(5));
    ProgramCache reader(ProgramCache::kDefaultCapacity, openCache(dir, bounded));
    ASSERT_TRUE(reader.get(writer(100)).ok());
    EXPECT_EQ(reader.diskHits(), 1u);
    bounded.maxTotalBytes = fs::file_size(paths[0]);
    openCache(dir, bounded)->trim();
    EXPECT_TRUE(fs::exists(paths[0]));
    EXPECT_FALSE(fs::exists(paths[2]));

    // Stores trim too.
    ProgramCache writerCache(ProgramCache::kDefaultCapacity, openCache(dir, bounded));
    ASSERT_TRUE(writerCache.get(writer(103)).ok());
    std::uint64_t left = 0;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".bin") left += e.file_size();
    EXPECT_LE(left, bounded.maxTotalBytes);
}

// [SECTION] Where the cache lives
TEST(ProgramCacheFolder, EnvironmentChoosesTheFolder) {
    const auto base = freshTempDir("program_cache_env");
    {
        ScopedEnv cache("RELEVO_PROGRAM_CACHE", "off");
        ScopedEnv xdg("XDG_CACHE_HOME", (base / "xdg").string());
        EXPECT_EQ(ProgramBinaryCache::directoryFromEnvironment(), "");
        EXPECT_EQ(ProgramBinaryCache::fromEnvironment(), nullptr);
        EXPECT_EQ(ProgramCache().diskCache(), nullptr);
    }
    {
        ScopedEnv cache("RELEVO_PROGRAM_CACHE", "OFF");
        EXPECT_EQ(ProgramBinaryCache::directoryFromEnvironment(), "");
    }
    {
        ScopedEnv cache("RELEVO_PROGRAM_CACHE", (base / "explicit" / "programs").string());
        ProgramCache c;
        ASSERT_NE(c.diskCache(), nullptr);
        EXPECT_EQ(c.diskCache()->directory(), (base / "explicit" / "programs").string());
        EXPECT_TRUE(std::filesystem::is_directory(base / "explicit" / "programs"));
    }
    {
        ScopedEnv cache("RELEVO_PROGRAM_CACHE", std::nullopt);
        ScopedEnv xdg("XDG_CACHE_HOME", (base / "xdg").string());
        EXPECT_EQ(ProgramBinaryCache::directoryFromEnvironment(), (base / "xdg" / "relevo" / "programs").string());
    }
    {
        ScopedEnv cache("RELEVO_PROGRAM_CACHE", "");
        ScopedEnv xdg("XDG_CACHE_HOME", "relative/not/allowed");
        ScopedEnv home("HOME", (base / "home").string());
        EXPECT_EQ(ProgramBinaryCache::directoryFromEnvironment(),
                  (base / "home" / ".cache" / "relevo" / "programs").string());
    }
    {
        ScopedEnv cache("RELEVO_PROGRAM_CACHE", std::nullopt);
        ScopedEnv xdg("XDG_CACHE_HOME", std::nullopt);
        ScopedEnv home("HOME", std::nullopt);
        EXPECT_EQ(ProgramBinaryCache::directoryFromEnvironment(), "");
        EXPECT_EQ(ProgramCache().diskCache(), nullptr);
    }
    {
        // A folder that cannot be made: no disk cache, and no error.
        writeAll((base / "file").string(), "x");
        ScopedEnv cache("RELEVO_PROGRAM_CACHE", (base / "file" / "programs").string());
        EXPECT_EQ(ProgramCache().diskCache(), nullptr);
    }
}

// With RELEVO_PROGRAM_CACHE=off every get() compiles, however often the sources were seen before.
TEST_F(ProgramCacheTest, OffDisablesTheDiskCache) {
    const auto dir = freshTempDir("program_cache_off");
    {
        ScopedEnv cache("RELEVO_PROGRAM_CACHE", dir.string());
        ProgramCache on;
        ASSERT_NE(on.diskCache(), nullptr);
        ASSERT_TRUE(on.get(writer(9)).ok());
    }
    ScopedEnv cache("RELEVO_PROGRAM_CACHE", "off");
    ProgramCache off;
    EXPECT_EQ(off.diskCache(), nullptr);
    ASSERT_TRUE(off.get(writer(9)).ok());
    EXPECT_EQ(off.diskHits(), 0u);
    EXPECT_EQ(off.compileCount(), 1u);
}

// Every ProgramCache user benefits: a second MaterialRenderer on the marble preset finds its programs
// on disk, and the loaded tessellated program draws the same image as the compiled one.
TEST_F(ProgramCacheTest, MaterialRendererProgramsComeFromDisk) {
    REQUIRE_PROGRAM_BINARIES();
    const auto dir = freshTempDir("program_cache_renderer");
    ScopedEnv env("RELEVO_PROGRAM_CACHE", dir.string());
    const Graph graph = loadPresetGraph(sourceDir() / "materials" / "marble.json");
    const RenderSettings settings = renderSettingsFor(graph.settings);
    auto draw = [&](MaterialRenderer& renderer) {
        Diagnostics d;
        EXPECT_TRUE(renderer.setGraph(graph, d));
        return drawVariant(renderer, ProgramKind::Tessellated, settings, OrbitCamera{}, 64, 48);
    };
    MaterialRenderer compiled(nullptr, (sourceDir() / "materials").string(), maxTessLevel());
    const Image a = draw(compiled);
    ASSERT_EQ(a.width, 64);

    const auto source = compiled.source(ProgramKind::Tessellated, programVariant(settings));
    ASSERT_TRUE(source) << source.error().message;
    ProgramSources sources;
    sources.vertex = source->stages.vertex;
    sources.tessControl = source->stages.tessControl;
    sources.tessEvaluation = source->stages.tessEvaluation;
    sources.fragment = source->stages.fragment;
    sources.compute = source->stages.compute;
    auto disk = openCache(dir);
    EXPECT_TRUE(std::filesystem::is_regular_file(disk->pathFor(sources)));
    EXPECT_NE(disk->load(sources), nullptr) << disk->lastRejection();

    MaterialRenderer loaded(nullptr, (sourceDir() / "materials").string(), maxTessLevel());
    const Image b = draw(loaded);
    ASSERT_EQ(b.width, 64);
    EXPECT_EQ(a.rgba, b.rgba);
}

// [SECTION] Building blocks
TEST(ProgramBinaryFile, Sha256KnownAnswers) {
    EXPECT_EQ(gl::toHex(gl::sha256("")), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(gl::toHex(gl::sha256("abc")), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(gl::toHex(gl::sha256("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    EXPECT_EQ(gl::toHex(gl::sha256(std::string(1000000, 'a'))),
              "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(ProgramBinaryFile, StrongHashDependsOnWhichStageHoldsTheText) {
    ProgramSources d, e;
    d.vertex = "ab";
    d.tessControl = "c";
    e.vertex = "a";
    e.tessControl = "bc";
    EXPECT_NE(gl::hashSourcesStrong(d), gl::hashSourcesStrong(e));
    EXPECT_EQ(gl::sourceBytes(d), 3u);
}

TEST(ProgramBinaryFile, RoundTripsAndRejectsDamage) {
    gl::ProgramBinaryFile file;
    file.format = 0x8741;
    file.driver = "Vendor\nRenderer\nVersion";
    file.sourceHash = gl::sha256("sources");
    file.sourceLength = 7;
    file.payload = std::string("\0binary\xff", 8);
    const std::string bytes = gl::encodeProgramBinaryFile(file);
    EXPECT_EQ(bytes.size(), 100u + file.driver.size() + file.payload.size());
    const auto back = gl::decodeProgramBinaryFile(bytes);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->format, file.format);
    EXPECT_EQ(back->driver, file.driver);
    EXPECT_EQ(back->sourceHash, file.sourceHash);
    EXPECT_EQ(back->sourceLength, file.sourceLength);
    EXPECT_EQ(back->payload, file.payload);

    std::string badMagic = bytes, badVersion = bytes, hugeDriver = bytes;
    badMagic[0] = 'X';
    badVersion[8] = 2;
    hugeDriver[99] = 1;  // a driver text of 16 MiB
    for (const std::string& broken : {badMagic, badVersion, hugeDriver, bytes.substr(0, bytes.size() - 1)})
        EXPECT_TRUE(relevo::test::failedWith(gl::decodeProgramBinaryFile(broken), ErrorCode::Schema));
    // A flipped bit in the payload, its checksum, its length or the driver's length is detected here; the
    // key fields (format, source length and hash, driver text) are compared with the expected key by load().
    for (std::size_t i = 16; i < bytes.size(); ++i) {
        if ((i >= 24 && i < 64) || (i >= 100 && i < 100 + file.driver.size())) continue;
        std::string flipped = bytes;
        flipped[i] = static_cast<char>(flipped[i] ^ 0x10);
        EXPECT_FALSE(gl::decodeProgramBinaryFile(flipped)) << "byte " << i;
    }
}

}  // namespace
}  // namespace relevo::render_test
