// relevo export's engine targets for every shipped preset: the Vulkan GLSL of every program passes
// glslangValidator -V (linked: every stage compiled and the interfaces matched), the SPIR-V glslang's library made is SPIR-V,
// SPIRV-Cross makes HLSL and MSL of exactly the stages app/export/spirv_cross_targets.h lists, and
// `relevo export --target` writes them and replaces an earlier export that has them.
// HLSL and MSL are checked by nothing else here (no fxc/dxc or Metal compiler on Linux).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "app/export/export_targets.h"
#include "app/export/spirv_compile.h"
#include "app/export/spirv_cross_targets.h"
#include "core/export_layout.h"
#include "core/preset.h"
#include "core/render_settings.h"
#include "core/validate.h"
#include "tests/support/files.h"
#include "tests/support/process.h"

namespace relevo {
namespace {

namespace fs = std::filesystem;
using relevo::test::runShell;
using relevo::test::shellQuote;

std::vector<fs::path> shippedPresets() {
    std::vector<fs::path> out;
    for (const auto& entry : fs::directory_iterator(fs::path(RELEVO_SOURCE_DIR) / "materials"))
        if (entry.is_regular_file() && entry.path().extension() == ".json") out.push_back(entry.path());
    std::sort(out.begin(), out.end());
    return out;
}

struct Assembled {
    std::vector<ExportProgram> programs;
    std::map<std::string, int> units;
};

// The programs as exportShaderSet assembles them.
Assembled assemble(const fs::path& preset) {
    PresetLoad load = loadPresetFile(preset.string());
    EXPECT_TRUE(load.preset) << preset;
    if (!load.preset) return {};
    const Graph& graph = load.preset->graph;
    const ValidatedGraph validated = validate(graph);
    EXPECT_TRUE(validated.ok) << preset;
    const MaterialGlsl material = generateMaterial(graph, validated);
    const ProgramVariant variant = programVariant(renderSettingsFor(graph.settings));
    Assembled out{{}, exportSamplerUnits(material)};
    for (auto [kind, name] : {std::pair{ProgramKind::Tessellated, "tessellated"}, std::pair{ProgramKind::Pom, "pom"}, std::pair{ProgramKind::Bake, "bake"}}) {
        auto program = assembleProgram(kind, material, variant);
        EXPECT_TRUE(program.ok()) << preset << " " << name;
        if (program) out.programs.push_back({name, program->stages});
    }
    return out;
}

const std::map<std::string, std::vector<std::string>> kStages{
    {"tessellated", {"vert", "tesc", "tese", "frag"}}, {"pom", {"vert", "tesc", "tese", "frag"}}, {"bake", {"vert", "frag"}}};

TEST(ExportTargets, EveryPresetsVulkanStagesPassGlslangAndCrossCompile) {
    const std::string validator = RELEVO_GLSLANG_VALIDATOR;
    ASSERT_FALSE(validator.empty()) << "glslangValidator was not found at configure time (Debian: apt install glslang-tools)";
    int stages = 0, translations = 0;
    for (const fs::path& preset : shippedPresets()) {
        const std::string what = preset.filename().string();
        const Assembled assembled = assemble(preset);
        auto files = targetFiles(ExportTargets{true, true, true}, assembled.programs, assembled.units);
        ASSERT_TRUE(files.ok()) << what << ": " << files.error().message;
        std::map<std::string, const std::string*> byPath;
        for (const ExportedFile& f : *files) byPath[f.path] = &f.bytes;

        const relevo::test::TempDir dir;
        for (const auto& [program, extensions] : kStages) {
            std::string linked;
            for (const std::string& ext : extensions) {
                const std::string base = program + "." + ext;
                ASSERT_TRUE(byPath.count("vulkan/" + base)) << what << ": no vulkan/" << base;
                relevo::test::writeBytes(dir.path() / base, *byPath["vulkan/" + base]);
                linked += " " + shellQuote((dir.path() / base).string());
                // SPIR-V: the magic number first, little-endian.
                const std::string* spv = byPath["vulkan/" + base + ".spv"];
                ASSERT_TRUE(spv && spv->size() > 20 && spv->size() % 4 == 0) << what << ": vulkan/" << base << ".spv";
                EXPECT_EQ(spv->substr(0, 4), std::string("\x03\x02\x23\x07", 4)) << what << ": " << base << ".spv";
                // Every stage SPIRV-Cross supports has its HLSL and MSL, the others none.
                const SpirvStage stage = ext == "vert" ? SpirvStage::Vertex : ext == "tesc" ? SpirvStage::TessControl
                                                                          : ext == "tese" ? SpirvStage::TessEvaluation
                                                                                          : SpirvStage::Fragment;
                for (auto [backend, path] : {std::pair{CrossBackend::Hlsl, "hlsl/" + base + ".hlsl"}, std::pair{CrossBackend::Msl, "msl/" + base + ".metal"}}) {
                    EXPECT_EQ(byPath.count(path) == 1, crossSupports(backend, stage)) << what << ": " << path;
                    if (byPath.count(path)) {
                        EXPECT_NE(byPath[path]->find(backend == CrossBackend::Hlsl ? "cbuffer RelevoUniforms" : "struct RelevoUniforms"), std::string::npos)
                            << what << ": " << path;
                        ++translations;
                    }
                }
                ++stages;
            }
            // -V: Vulkan semantics (no loose uniforms, explicit locations and bindings), linked as one program.
            std::string command = shellQuote(validator) + " -V -l -o /dev/null" + linked;
            relevo::test::CommandResult result = runShell(command);
            EXPECT_EQ(result.exitCode, 0) << what << ": glslangValidator -V rejects the Vulkan " << program << " program:\n" << result.out;
        }
        // layout.json: each program's block members at increasing std140 offsets inside its size.
        ASSERT_TRUE(byPath.count("vulkan/layout.json")) << what;
        const nlohmann::json layout = nlohmann::json::parse(*byPath["vulkan/layout.json"]);
        for (const auto& [program, extensions] : kStages) {
            const nlohmann::json& block = layout.at("programs").at(program).at("uniformBlock");
            int last = -1;
            for (const auto& m : block.at("members")) {
                EXPECT_GT(m.at("offset").get<int>(), last) << what << " " << program << " " << m.at("name");
                last = m.at("offset").get<int>();
            }
            EXPECT_LT(last, block.at("size").get<int>()) << what << " " << program;
            EXPECT_GE(block.at("members").size(), 5u) << what << " " << program;
        }
    }
    EXPECT_EQ(stages, 10 * static_cast<int>(shippedPresets().size()));
    EXPECT_EQ(translations, (6 + 10) * static_cast<int>(shippedPresets().size()));
}

// The table in app/export/spirv_cross_targets.h, as SPIRV-Cross itself answers: HLSL refuses the
// tessellation stages, everything else translates.
TEST(ExportTargets, SpirvCrossTakesTheStagesItsTableSays) {
    const Assembled assembled = assemble(fs::path(RELEVO_SOURCE_DIR) / "materials" / "marble.json");
    ASSERT_EQ(assembled.programs.size(), 3u);
    auto vulkan = layOutProgram(assembled.programs[0].stages, LayoutFlavour::Vulkan, assembled.units);
    ASSERT_TRUE(vulkan.ok()) << vulkan.error().message;
    auto modules = compileVulkanSpirv("tessellated", vulkan->stages);
    ASSERT_TRUE(modules.ok()) << modules.error().message;
    ASSERT_EQ(modules->size(), 4u);
    for (const SpirvModule& m : *modules)
        for (CrossBackend backend : {CrossBackend::Hlsl, CrossBackend::Msl}) {
            auto source = crossCompile(backend, m, "tessellated." + std::string(spirvStageExtension(m.stage)));
            EXPECT_EQ(source.ok(), crossSupports(backend, m.stage)) << spirvStageExtension(m.stage) << (backend == CrossBackend::Hlsl ? " HLSL" : " MSL")
                                                                    << (source.ok() ? "" : ": " + source.error().message);
            if (!source.ok()) {
                EXPECT_EQ(source.error().code, ErrorCode::Shader);
            }
        }
}

TEST(ExportTargets, GlslangErrorsAreShaderErrorsNamingTheStage) {
    StageSources broken;
    broken.vertex = "#version 450 core\nvoid main() { gl_Position = undeclared; }\n";
    auto modules = compileVulkanSpirv("bake", broken);
    ASSERT_FALSE(modules.ok());
    EXPECT_EQ(modules.error().code, ErrorCode::Shader);
    EXPECT_NE(modules.error().message.find("bake.vert"), std::string::npos) << modules.error().message;
    EXPECT_NE(modules.error().message.find("undeclared"), std::string::npos) << modules.error().message;
}

std::set<std::string> filesUnder(const fs::path& dir) {
    std::set<std::string> out;
    for (const auto& entry : fs::recursive_directory_iterator(dir))
        if (entry.is_regular_file()) out.insert(fs::relative(entry.path(), dir).string());
    return out;
}

TEST(ExportTargets, TheCommandWritesEachTargetAndReplacesAnEarlierExportWithThem) {
    const relevo::test::TempDir temp;
    const fs::path dir = temp.path() / "out";
    const std::string preset = shellQuote((fs::path(RELEVO_SOURCE_DIR) / "materials" / "perlin.json").string());
    const std::string exportTo = shellQuote(RELEVO_BINARY) + " export " + preset + " -o " + shellQuote(dir.string());
    relevo::test::CommandResult all = runShell(exportTo + " --target all");
    ASSERT_EQ(all.exitCode, 0) << all.out;
    const std::set<std::string> written = filesUnder(dir);
    for (const char* f : {"tessellated.vert", "uniforms.json", "vulkan/pom.tese.spv", "vulkan/pom.tese", "vulkan/layout.json", "hlsl/pom.frag.hlsl",
                          "msl/tessellated.tesc.metal"})
        EXPECT_TRUE(written.count(f)) << f;
    EXPECT_FALSE(written.count("hlsl/pom.tesc.hlsl"));
    // GL (14 stages of tessellated, POM, bake and mesh, material.glsl, 4 maps, uniforms.json, README.md),
    // vulkan (GLSL, SPIR-V, layout.json), hlsl (vertex and fragment stages), msl
    EXPECT_EQ(written.size(), 21u + 29u + 8u + 14u);

    // An earlier export with target folders is replaced; gl alone leaves no target folder.
    relevo::test::CommandResult gl = runShell(exportTo);
    ASSERT_EQ(gl.exitCode, 0) << gl.out;
    EXPECT_EQ(filesUnder(dir).size(), 21u);
    EXPECT_FALSE(fs::exists(dir / "vulkan"));
    relevo::test::CommandResult msl = runShell(exportTo + " --target msl");
    ASSERT_EQ(msl.exitCode, 0) << msl.out;
    EXPECT_EQ(filesUnder(dir).size(), 35u);

    // A file of another kind in a target folder: not an export's, so the folder is kept.
    relevo::test::writeBytes(dir / "msl" / "notes.txt", "mine");
    relevo::test::CommandResult refused = runShell(exportTo + " --target vulkan");
    EXPECT_NE(refused.exitCode, 0);
    EXPECT_NE(refused.out.find("not a Relevo export"), std::string::npos) << refused.out;
    EXPECT_EQ(relevo::test::readBytes(dir / "msl" / "notes.txt"), "mine");

    relevo::test::CommandResult bad = runShell(exportTo + " --target d3d");
    EXPECT_NE(bad.exitCode, 0);
    EXPECT_NE(bad.out.find("--target must be gl, vulkan, hlsl, msl or all"), std::string::npos) << bad.out;
}

}  // namespace
}  // namespace relevo
