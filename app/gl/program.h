// Compiles and links GL programs from per-stage sources, caches them (in memory: a bounded LRU keyed by
// the full sources; on disk: app/gl/program_binary_cache.h), and sets uniforms by name.
#pragma once

#include "app/gl/objects.h"
#include "core/diagnostic.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace relevo::gl {

enum class Stage { Vertex, TessControl, TessEvaluation, Geometry, Fragment, Compute };

// "vertex", "tess control", "tess evaluation", "geometry", "fragment", "compute".
const char* stageName(Stage stage);
GLenum stageShaderType(Stage stage);

// One string per stage; an empty string means the stage is absent.
struct ProgramSources {
    std::string vertex;
    std::string tessControl;
    std::string tessEvaluation;
    std::string geometry;
    std::string fragment;
    std::string compute;

    const std::string& source(Stage stage) const;
    bool operator==(const ProgramSources&) const = default;
};

struct ProgramError {
    // The stage whose compile failed; empty for link failures and for invalid stage combinations.
    std::optional<Stage> stage;
    // The driver's info log, verbatim (or our own explanation when no driver call was made).
    std::string log;

    // "<stage> shader: <log>" or "link: <log>".
    std::string describe() const;
};

// A linked program plus the uniform location lookups made on it.
class LinkedProgram {
public:
    explicit LinkedProgram(Program program);
    LinkedProgram(LinkedProgram&&) noexcept = default;
    LinkedProgram& operator=(LinkedProgram&&) noexcept = default;

    GLuint id() const { return program_.id(); }
    void use() const { glUseProgram(program_.id()); }
    // The driver's link log, which can hold warnings even when linking succeeded.
    const std::string& linkLog() const { return linkLog_; }

    // -1 when the uniform does not exist or was optimised away; looked up once per name.
    GLint uniformLocation(std::string_view name) const;

    // Each returns false when the uniform is not active, which callers may ignore (editing a
    // shader often removes uniforms). They use glProgramUniform*, so no program needs binding.
    bool set(std::string_view name, float v);
    bool set(std::string_view name, int v);
    bool set(std::string_view name, unsigned v);
    bool set(std::string_view name, const glm::vec2& v);
    bool set(std::string_view name, const glm::vec3& v);
    bool set(std::string_view name, const glm::vec4& v);
    bool set(std::string_view name, const glm::ivec2& v);
    bool set(std::string_view name, const glm::mat3& m);
    bool set(std::string_view name, const glm::mat4& m);
    // Raw arrays for callers without glm; matrices are column-major.
    bool setVec2(std::string_view name, const float* v, GLsizei count = 1);
    bool setVec3(std::string_view name, const float* v, GLsizei count = 1);
    bool setVec4(std::string_view name, const float* v, GLsizei count = 1);
    bool setFloats(std::string_view name, const float* v, GLsizei count);
    bool setMat3(std::string_view name, const float* m, GLsizei count = 1);
    bool setMat4(std::string_view name, const float* m, GLsizei count = 1);

private:
    friend struct ProgramBuilder;

    // Transparent so lookups by string_view do not build a std::string each call.
    struct NameHash {
        using is_transparent = void;
        std::size_t operator()(std::string_view s) const noexcept { return std::hash<std::string_view>{}(s); }
    };

    Program program_;
    std::string linkLog_;
    mutable std::unordered_map<std::string, GLint, NameHash, std::equal_to<>> locations_;
};

struct ProgramResult {
    // Set on success. Shared so a cache and its users can hold the same program.
    std::shared_ptr<LinkedProgram> program;
    std::vector<ProgramError> errors;

    bool ok() const { return program != nullptr; }
    // All errors, one describe() per line.
    std::string errorText() const;
    // Each error as an ErrorCode::Shader diagnostic, its message describe() (no file or line: mapping
    // the log to nodes and files is the caller's, e.g. MaterialRenderer through the #line markers).
    Diagnostics diagnostics() const;
};

struct CompileOptions {
    // Sets GL_PROGRAM_BINARY_RETRIEVABLE_HINT before linking, for glGetProgramBinary afterwards.
    bool retrievableBinary = false;
};

// Needs a current context. Never throws: failures come back as errors.
ProgramResult compileProgram(const ProgramSources& sources);
ProgramResult compileProgram(const ProgramSources& sources, const CompileOptions& options);

// FNV-1a over every stage (with stage tags and lengths so moving text between stages changes it).
std::uint64_t hashSources(const ProgramSources& sources);

class ProgramBinaryCache;

// Results by sources: a least-recently-used cache of at most capacity() entries. Lookups hash the
// sources (hashSources) and then compare the full text with the copy each entry keeps, so a hash
// collision never returns another program. Failed results are cached too, so a broken edit is compiled
// once, not every frame. On a miss a disk cache (when there is one) is tried before compiling, and a
// program compiled and linked successfully is stored there.
//
// Lifetime: the reference get() returns, the pointer find() returns, and the ProgramResult they point
// to stay valid until the next call of get(), erase(), clear() or setCapacity() on this cache (or its
// destruction). In fact only a get() that misses while the cache is full evicts (the least recently
// used entry), but callers must not rely on more than the rule above. To keep a program beyond it,
// copy ProgramResult::program (a shared_ptr): an evicted entry's program lives on while someone holds it.
class ProgramCache {
public:
    static constexpr std::size_t kDefaultCapacity = 64;

    // Uses the disk cache the environment names (ProgramBinaryCache::fromEnvironment(): the
    // RELEVO_PROGRAM_CACHE folder or "off", else $XDG_CACHE_HOME/relevo/programs, else
    // ~/.cache/relevo/programs), when it can be made.
    explicit ProgramCache(std::size_t capacity = kDefaultCapacity);
    // Uses diskCache, or no disk cache when it is null.
    ProgramCache(std::size_t capacity, std::shared_ptr<ProgramBinaryCache> diskCache);
    ~ProgramCache();
    ProgramCache(const ProgramCache&) = delete;
    ProgramCache& operator=(const ProgramCache&) = delete;
    ProgramCache(ProgramCache&&) noexcept;
    ProgramCache& operator=(ProgramCache&&) noexcept;

    // Marks the entry most recently used; compiles (or loads from disk) on a miss, first evicting the
    // least recently used entry when the cache is full.
    const ProgramResult& get(const ProgramSources& sources);
    // Does not change the order of use.
    const ProgramResult* find(const ProgramSources& sources) const;
    bool erase(const ProgramSources& sources);
    void clear();

    // At least 1 (0 is taken as 1); lowering it evicts the least recently used entries at once.
    void setCapacity(std::size_t capacity);
    std::size_t capacity() const { return capacity_; }
    std::size_t size() const { return entries_.size(); }
    // How many times get() compiled from source, for checking that the caches work.
    std::size_t compileCount() const { return compiles_; }
    // How many times get() loaded a program from the disk cache instead of compiling.
    std::size_t diskHits() const { return diskHits_; }
    // How many entries were evicted to keep within capacity().
    std::size_t evictions() const { return evictions_; }
    // Null when there is no disk cache.
    ProgramBinaryCache* diskCache() const { return disk_.get(); }

    // For tests: replaces hashSources (e.g. by a constant, to force collisions) and re-indexes.
    using HashFunction = std::uint64_t (*)(const ProgramSources&);
    void setHashFunctionForTesting(HashFunction hash);

private:
    struct Entry {
        std::uint64_t hash = 0;
        ProgramSources sources;
        ProgramResult result;
    };
    using Order = std::list<Entry>;  // most recently used first; nodes never move in memory

    std::optional<Order::iterator> lookup(const ProgramSources& sources, std::uint64_t hash) const;
    void unindex(Order::iterator entry);
    void evictTo(std::size_t count);

    std::size_t capacity_ = kDefaultCapacity;
    HashFunction hash_ = &hashSources;
    Order order_;
    std::unordered_multimap<std::uint64_t, Order::iterator> entries_;
    std::shared_ptr<ProgramBinaryCache> disk_;
    std::size_t compiles_ = 0;
    std::size_t diskHits_ = 0;
    std::size_t evictions_ = 0;
};

}  // namespace relevo::gl
