// Compiles and links GL programs from per-stage sources, caches them by source hash, and sets uniforms by name.
#pragma once

#include "app/gl/objects.h"

#include <glm/glm.hpp>

#include <cstdint>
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
};

// Needs a current context. Never throws: failures come back as errors.
ProgramResult compileProgram(const ProgramSources& sources);

// FNV-1a over every stage (with stage tags and lengths so moving text between stages changes it).
std::uint64_t hashSources(const ProgramSources& sources);

// Keyed by hashSources; failed results are cached too so a broken edit is compiled once, not every frame.
class ProgramCache {
public:
    // The reference stays valid until clear() or erase() of that entry.
    const ProgramResult& get(const ProgramSources& sources);
    const ProgramResult* find(const ProgramSources& sources) const;
    bool erase(const ProgramSources& sources);
    void clear();

    std::size_t size() const { return entries_.size(); }
    // How many times get() actually compiled, for checking that the cache works.
    std::size_t compileCount() const { return compiles_; }

private:
    std::unordered_map<std::uint64_t, ProgramResult> entries_;
    std::size_t compiles_ = 0;
};

}  // namespace relevo::gl
