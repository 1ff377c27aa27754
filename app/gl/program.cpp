// Program compilation, linking, caching and uniform setting.
#include "app/gl/program.h"

#include "app/gl/program_binary_cache.h"

#include <glm/gtc/type_ptr.hpp>

#include <array>
#include <iterator>
#include <optional>

namespace relevo::gl {

namespace {

constexpr std::array<Stage, 6> kStages{Stage::Vertex, Stage::TessControl, Stage::TessEvaluation,
                                       Stage::Geometry, Stage::Fragment, Stage::Compute};

std::string shaderLog(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
    GLsizei written = 0;
    if (length > 0) glGetShaderInfoLog(shader, length, &written, log.data());
    log.resize(static_cast<std::size_t>(written));
    return log;
}

std::string programLog(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
    GLsizei written = 0;
    if (length > 0) glGetProgramInfoLog(program, length, &written, log.data());
    log.resize(static_cast<std::size_t>(written));
    return log;
}

// Some drivers report failure with an empty log; a failure must still say something.
std::string orPlaceholder(std::string log) {
    return log.empty() ? std::string("(the driver gave no log)") : log;
}

}  // namespace

const char* stageName(Stage stage) {
    switch (stage) {
        case Stage::Vertex: return "vertex";
        case Stage::TessControl: return "tess control";
        case Stage::TessEvaluation: return "tess evaluation";
        case Stage::Geometry: return "geometry";
        case Stage::Fragment: return "fragment";
        case Stage::Compute: return "compute";
    }
    return "unknown";
}

GLenum stageShaderType(Stage stage) {
    switch (stage) {
        case Stage::Vertex: return GL_VERTEX_SHADER;
        case Stage::TessControl: return GL_TESS_CONTROL_SHADER;
        case Stage::TessEvaluation: return GL_TESS_EVALUATION_SHADER;
        case Stage::Geometry: return GL_GEOMETRY_SHADER;
        case Stage::Fragment: return GL_FRAGMENT_SHADER;
        case Stage::Compute: return GL_COMPUTE_SHADER;
    }
    return GL_NONE;
}

const std::string& ProgramSources::source(Stage stage) const {
    switch (stage) {
        case Stage::Vertex: return vertex;
        case Stage::TessControl: return tessControl;
        case Stage::TessEvaluation: return tessEvaluation;
        case Stage::Geometry: return geometry;
        case Stage::Fragment: return fragment;
        case Stage::Compute: return compute;
    }
    return vertex;
}

std::string ProgramError::describe() const {
    return (stage ? std::string(stageName(*stage)) + " shader: " : std::string("link: ")) + log;
}

Diagnostics ProgramResult::diagnostics() const {
    Diagnostics out;
    for (const ProgramError& e : errors) out.push_back(Diagnostic::error(ErrorCode::Shader, e.describe()));
    return out;
}

std::string ProgramResult::errorText() const {
    std::string text;
    for (const auto& e : errors) {
        if (!text.empty()) text += "\n";
        text += e.describe();
    }
    return text;
}

struct ProgramBuilder {
    static ProgramResult build(const ProgramSources& sources, const CompileOptions& options) {
        ProgramResult result;
        const bool compute = !sources.compute.empty();
        bool graphics = false;
        for (Stage s : kStages)
            if (s != Stage::Compute && !sources.source(s).empty()) graphics = true;
        // Checked here because drivers word these link errors very differently, if at all.
        if (!compute && !graphics) {
            result.errors.push_back({std::nullopt, "no shader stage has source"});
            return result;
        }
        if (compute && graphics) {
            result.errors.push_back({std::nullopt, "a compute shader cannot share a program with graphics stages"});
            return result;
        }
        if (graphics && sources.vertex.empty()) {
            result.errors.push_back({std::nullopt, "a graphics program needs a vertex shader"});
            return result;
        }

        // Compile every present stage even after a failure, so one pass reports all broken stages.
        std::vector<Shader> shaders;
        for (Stage s : kStages) {
            const std::string& text = sources.source(s);
            if (text.empty()) continue;
            Shader shader = Shader::create(stageShaderType(s));
            if (!shader) {
                result.errors.push_back({s, "glCreateShader failed"});
                continue;
            }
            const GLchar* ptr = text.c_str();
            const auto length = static_cast<GLint>(text.size());
            glShaderSource(shader.id(), 1, &ptr, &length);
            glCompileShader(shader.id());
            GLint status = GL_FALSE;
            glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &status);
            if (status != GL_TRUE) {
                result.errors.push_back({s, orPlaceholder(shaderLog(shader.id()))});
                continue;
            }
            shaders.push_back(std::move(shader));
        }
        if (!result.errors.empty()) return result;

        Program program = Program::create();
        if (!program) {
            result.errors.push_back({std::nullopt, "glCreateProgram failed"});
            return result;
        }
        for (const auto& shader : shaders) glAttachShader(program.id(), shader.id());
        if (options.retrievableBinary) glProgramParameteri(program.id(), GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
        glLinkProgram(program.id());
        GLint linked = GL_FALSE;
        glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
        std::string log = programLog(program.id());
        // Detached so the shader objects are freed now rather than when the program dies.
        for (const auto& shader : shaders) glDetachShader(program.id(), shader.id());
        if (linked != GL_TRUE) {
            result.errors.push_back({std::nullopt, orPlaceholder(std::move(log))});
            return result;
        }
        auto linkedProgram = std::make_shared<LinkedProgram>(std::move(program));
        linkedProgram->linkLog_ = std::move(log);
        result.program = std::move(linkedProgram);
        return result;
    }
};

ProgramResult compileProgram(const ProgramSources& sources) { return ProgramBuilder::build(sources, CompileOptions{}); }

ProgramResult compileProgram(const ProgramSources& sources, const CompileOptions& options) {
    return ProgramBuilder::build(sources, options);
}

std::uint64_t hashSources(const ProgramSources& sources) {
    std::uint64_t h = 14695981039346656037ull;
    auto mix = [&h](unsigned char byte) {
        h ^= byte;
        h *= 1099511628211ull;
    };
    for (Stage s : kStages) {
        const std::string& text = sources.source(s);
        mix(static_cast<unsigned char>(static_cast<int>(s) + 1));
        std::uint64_t length = text.size();
        for (int i = 0; i < 8; ++i) mix(static_cast<unsigned char>((length >> (8 * i)) & 0xffu));
        for (char c : text) mix(static_cast<unsigned char>(c));
    }
    return h;
}

ProgramCache::ProgramCache(std::size_t capacity) : ProgramCache(capacity, ProgramBinaryCache::fromEnvironment()) {}

ProgramCache::ProgramCache(std::size_t capacity, std::shared_ptr<ProgramBinaryCache> diskCache)
    : capacity_(capacity > 0 ? capacity : 1), disk_(std::move(diskCache)) {}

ProgramCache::~ProgramCache() = default;
ProgramCache::ProgramCache(ProgramCache&&) noexcept = default;
ProgramCache& ProgramCache::operator=(ProgramCache&&) noexcept = default;

std::optional<ProgramCache::Order::iterator> ProgramCache::lookup(const ProgramSources& sources, std::uint64_t hash) const {
    auto [first, last] = entries_.equal_range(hash);
    for (auto it = first; it != last; ++it)
        if (it->second->sources == sources) return it->second;  // the full text, never the hash alone
    return std::nullopt;
}

void ProgramCache::unindex(Order::iterator entry) {
    auto [first, last] = entries_.equal_range(entry->hash);
    for (auto it = first; it != last; ++it)
        if (it->second == entry) {
            entries_.erase(it);
            return;
        }
}

void ProgramCache::evictTo(std::size_t count) {
    while (order_.size() > count) {
        auto last = std::prev(order_.end());
        unindex(last);
        order_.erase(last);
        ++evictions_;
    }
}

const ProgramResult& ProgramCache::get(const ProgramSources& sources) {
    const std::uint64_t hash = hash_(sources);
    if (auto found = lookup(sources, hash)) {
        order_.splice(order_.begin(), order_, *found);  // most recently used; the node stays where it is
        return (*found)->result;
    }
    // Evict before adding, so the new entry is never the one to go.
    evictTo(capacity_ - 1);
    ProgramResult result;
    const bool disk = disk_ && ProgramBinaryCache::supported();
    if (disk) {
        if (std::shared_ptr<LinkedProgram> loaded = disk_->load(sources)) {
            result.program = std::move(loaded);
            ++diskHits_;
        }
    }
    if (!result.ok()) {
        ++compiles_;
        result = compileProgram(sources, CompileOptions{disk});
        if (disk && result.ok()) disk_->store(sources, *result.program);
    }
    order_.push_front(Entry{hash, sources, std::move(result)});
    entries_.emplace(hash, order_.begin());
    return order_.front().result;
}

const ProgramResult* ProgramCache::find(const ProgramSources& sources) const {
    auto found = lookup(sources, hash_(sources));
    return found ? &(*found)->result : nullptr;
}

bool ProgramCache::erase(const ProgramSources& sources) {
    auto found = lookup(sources, hash_(sources));
    if (!found) return false;
    unindex(*found);
    order_.erase(*found);
    return true;
}

void ProgramCache::clear() {
    entries_.clear();
    order_.clear();
}

void ProgramCache::setCapacity(std::size_t capacity) {
    capacity_ = capacity > 0 ? capacity : 1;
    evictTo(capacity_);
}

void ProgramCache::setHashFunctionForTesting(HashFunction hash) {
    hash_ = hash ? hash : &hashSources;
    entries_.clear();
    for (auto it = order_.begin(); it != order_.end(); ++it) {
        it->hash = hash_(it->sources);
        entries_.emplace(it->hash, it);
    }
}

LinkedProgram::LinkedProgram(Program program) : program_(std::move(program)) {}

GLint LinkedProgram::uniformLocation(std::string_view name) const {
    if (auto it = locations_.find(name); it != locations_.end()) return it->second;
    const std::string key(name);
    const GLint location = glGetUniformLocation(program_.id(), key.c_str());
    locations_.emplace(key, location);
    return location;
}

bool LinkedProgram::set(std::string_view name, float v) {
    const GLint l = uniformLocation(name);
    if (l < 0) return false;
    glProgramUniform1f(id(), l, v);
    return true;
}

bool LinkedProgram::set(std::string_view name, int v) {
    const GLint l = uniformLocation(name);
    if (l < 0) return false;
    glProgramUniform1i(id(), l, v);
    return true;
}

bool LinkedProgram::set(std::string_view name, unsigned v) {
    const GLint l = uniformLocation(name);
    if (l < 0) return false;
    glProgramUniform1ui(id(), l, v);
    return true;
}

bool LinkedProgram::set(std::string_view name, const glm::vec2& v) { return setVec2(name, glm::value_ptr(v)); }
bool LinkedProgram::set(std::string_view name, const glm::vec3& v) { return setVec3(name, glm::value_ptr(v)); }
bool LinkedProgram::set(std::string_view name, const glm::vec4& v) { return setVec4(name, glm::value_ptr(v)); }
bool LinkedProgram::set(std::string_view name, const glm::mat3& m) { return setMat3(name, glm::value_ptr(m)); }
bool LinkedProgram::set(std::string_view name, const glm::mat4& m) { return setMat4(name, glm::value_ptr(m)); }

bool LinkedProgram::set(std::string_view name, const glm::ivec2& v) {
    const GLint l = uniformLocation(name);
    if (l < 0) return false;
    glProgramUniform2i(id(), l, v.x, v.y);
    return true;
}

bool LinkedProgram::setFloats(std::string_view name, const float* v, GLsizei count) {
    const GLint l = uniformLocation(name);
    if (l < 0) return false;
    glProgramUniform1fv(id(), l, count, v);
    return true;
}

bool LinkedProgram::setVec2(std::string_view name, const float* v, GLsizei count) {
    const GLint l = uniformLocation(name);
    if (l < 0) return false;
    glProgramUniform2fv(id(), l, count, v);
    return true;
}

bool LinkedProgram::setVec3(std::string_view name, const float* v, GLsizei count) {
    const GLint l = uniformLocation(name);
    if (l < 0) return false;
    glProgramUniform3fv(id(), l, count, v);
    return true;
}

bool LinkedProgram::setVec4(std::string_view name, const float* v, GLsizei count) {
    const GLint l = uniformLocation(name);
    if (l < 0) return false;
    glProgramUniform4fv(id(), l, count, v);
    return true;
}

bool LinkedProgram::setMat3(std::string_view name, const float* m, GLsizei count) {
    const GLint l = uniformLocation(name);
    if (l < 0) return false;
    glProgramUniformMatrix3fv(id(), l, count, GL_FALSE, m);
    return true;
}

bool LinkedProgram::setMat4(std::string_view name, const float* m, GLsizei count) {
    const GLint l = uniformLocation(name);
    if (l < 0) return false;
    glProgramUniformMatrix4fv(id(), l, count, GL_FALSE, m);
    return true;
}

}  // namespace relevo::gl
