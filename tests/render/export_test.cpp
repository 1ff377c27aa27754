// Issue test 3: every shipped preset's exported shader set (the built `relevo export`) passes
// glslangValidator -G (SPIR-V for OpenGL: explicit layouts everywhere) as linked programs, and
// uniforms.json lists every active uniform of the GL program built from exactly those files, with
// its GLSL type (samplers included).
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/gl/program.h"
#include "app/render/noise_tables.h"
#include "render_test_support.h"
#include "tests/support/files.h"

namespace relevo::render_test {
namespace {


std::vector<std::uint8_t> decodeBase64(const std::string& text) {
    const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::vector<std::uint8_t> out;
    std::uint32_t bits = 0;
    int count = 0;
    for (char c : text) {
        const std::size_t d = digits.find(c);
        if (d == std::string::npos) continue;  // '=' padding
        bits = bits << 6 | static_cast<std::uint32_t>(d);
        if ((count += 6) >= 8) out.push_back(static_cast<std::uint8_t>(bits >> (count -= 8) & 255));
    }
    return out;
}

std::string glslType(GLenum type) {
    switch (type) {
        case GL_FLOAT: return "float";
        case GL_FLOAT_VEC2: return "vec2";
        case GL_FLOAT_VEC3: return "vec3";
        case GL_FLOAT_VEC4: return "vec4";
        case GL_INT: return "int";
        case GL_INT_VEC2: return "ivec2";
        case GL_FLOAT_MAT3: return "mat3";
        case GL_FLOAT_MAT4: return "mat4";
        case GL_SAMPLER_2D: return "sampler2D";
        case GL_UNSIGNED_INT_SAMPLER_2D: return "usampler2D";
        default: return "GL type " + std::to_string(type);
    }
}

// name → type of the program's active uniforms (block members excluded: the export has none).
std::map<std::string, std::string> activeUniforms(GLuint program) {
    std::map<std::string, std::string> out;
    GLint count = 0, maxLength = 0;
    glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
    glGetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &maxLength);
    std::vector<char> name(static_cast<std::size_t>(std::max(maxLength, 1)));
    for (GLint i = 0; i < count; ++i) {
        GLint size = 0;
        GLenum type = 0;
        GLsizei length = 0;
        glGetActiveUniform(program, static_cast<GLuint>(i), maxLength, &length, &size, &type, name.data());
        std::string n(name.data(), static_cast<std::size_t>(length));
        if (n.size() > 3 && n.compare(n.size() - 3, 3, "[0]") == 0) n.resize(n.size() - 3);
        out[n] = glslType(type);
    }
    return out;
}

// The uniforms a program's user finds in uniforms.json: the program's own list (settings, parameters,
// host uniforms, samplers), and the textures bound by layout(binding) (the noise table).
std::map<std::string, std::string> listedUniforms(const nlohmann::json& doc, const std::string& program) {
    std::map<std::string, std::string> out;
    for (const auto& p : doc.at("programs"))
        if (p.at("name") == program)
            for (const auto& u : p.at("uniforms")) out[u.at("name").get<std::string>()] = u.at("type").get<std::string>();
    for (const auto& t : doc.at("textures")) out.emplace(t.at("name").get<std::string>(), t.at("type").get<std::string>());
    return out;
}

struct ExportedProgram {
    const char* name;
    std::vector<const char*> files;
};

const ExportedProgram kPrograms[] = {
    {"tessellated", {"tessellated.vert", "tessellated.tesc", "tessellated.tese", "tessellated.frag"}},
    {"pom", {"pom.vert", "pom.tesc", "pom.tese", "pom.frag"}},
    {"bake", {"bake.vert", "bake.frag"}},
    {"mesh", {"mesh.vert", "mesh.tesc", "mesh.tese", "mesh.frag"}},
};

class ExportTest : public RenderTest {};

TEST_F(ExportTest, EveryPresetExportPassesGlslangAndListsEveryActiveUniform) {
    const std::string validator = RELEVO_GLSLANG_VALIDATOR;
    ASSERT_FALSE(validator.empty()) << "glslangValidator was not found at configure time (Debian: apt install glslang-tools)";
    ASSERT_TRUE(std::filesystem::exists(validator)) << validator;
    int checkedUniforms = 0, checkedPrograms = 0;
    for (const auto& preset : shippedPresets()) {
        const std::string what = preset.filename().string();
        const auto dir = freshTempDir("export_" + preset.stem().string());
        std::string output;
        ASSERT_EQ(runCommand(shellQuote(RELEVO_BINARY) + " export " + shellQuote(preset.string()) + " --bake-size 64 -o " + shellQuote(dir.string()), output), 0)
            << what << ":\n" << output;

        nlohmann::json doc;
        try {
            doc = nlohmann::json::parse(relevo::test::readBytes(dir / "uniforms.json"));
        } catch (const std::exception& e) {
            FAIL() << what << ": uniforms.json does not parse: " << e.what();
        }
        EXPECT_EQ(doc.value("format", ""), "relevo-shader-export") << what;
        // Programs that read noise come with the table they sample (kDefaultNoiseLookup's), as data.
        if (doc.contains("noiseTable")) {
            const auto& t = doc["noiseTable"];
            EXPECT_EQ(t.at("unit").get<int>(), kNoiseTableUnit) << what;
            EXPECT_TRUE(decodeBase64(t.at("data").get<std::string>()) == noiseTableTexels()) << what;
        }

        for (const ExportedProgram& program : kPrograms) {
            std::string files;
            for (const char* f : program.files) files += " " + shellQuote((dir / f).string());
            // -G: SPIR-V for OpenGL, which needs explicit locations and bindings everywhere (linked: -G implies -l).
            EXPECT_EQ(runCommand(shellQuote(validator) + " -G -o /dev/null" + files, output), 0)
                << what << ": glslangValidator -G rejects the linked " << program.name << " program:\n" << output;

            gl::ProgramSources sources;
            for (const char* f : program.files) {
                const std::string ext = std::filesystem::path(f).extension().string();
                std::string& stage = ext == ".vert" ? sources.vertex : ext == ".tesc" ? sources.tessControl
                                                                       : ext == ".tese" ? sources.tessEvaluation
                                                                                        : sources.fragment;
                stage = relevo::test::readBytes(dir / f);
            }
            const gl::ProgramResult result = gl::compileProgram(sources);
            ASSERT_TRUE(result.ok()) << what << ": " << program.name << " does not link in GL:\n" << result.errorText();
            const auto active = activeUniforms(result.program->id());
            const auto listed = listedUniforms(doc, program.name);
            EXPECT_GE(active.size(), 3u) << what << " " << program.name;
            for (const auto& [name, type] : active) {
                auto it = listed.find(name);
                EXPECT_TRUE(it != listed.end()) << what << ": active uniform " << type << " " << name << " of " << program.name
                                            << " is not in uniforms.json";
                if (it != listed.end()) {
                    EXPECT_EQ(it->second, type) << what << ": " << name << " in " << program.name;
                }
                ++checkedUniforms;
            }
            ++checkedPrograms;
        }
    }
    EXPECT_EQ(checkedPrograms, static_cast<int>(std::size(kPrograms) * shippedPresets().size()));
    EXPECT_GT(checkedUniforms, 100);
}

}  // namespace
}  // namespace relevo::render_test
