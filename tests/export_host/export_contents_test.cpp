// What an export holds (issue #14): uniforms.json's typed values and parameter descriptions, POM's true
// height range, material.glsl compiling in a shader of our own, no exported text citing Relevo's own
// files, --line-directives, and a preset's image copied with its description.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "tests/export_host/export_test_support.h"
#include "tests/support/files.h"

namespace relevo::export_test {
namespace {

namespace fs = std::filesystem;
using test::shellQuote;

const std::string kMaterials = std::string(RELEVO_SOURCE_DIR) + "/materials/";

// Exports preset into dir/name with extra flags; the folder, or an empty path with a test failure.
fs::path exportTo(const fs::path& dir, const std::string& preset, const std::string& flags = "") {
    const fs::path out = dir / "export";
    auto r = test::runShell(relevoCommand("export " + shellQuote(preset) + " --bake-size 64 " + flags + " -o " + shellQuote(out.string())));
    EXPECT_EQ(r.exitCode, 0) << r.out;
    return r.exitCode == 0 ? out : fs::path();
}

nlohmann::json manifest(const fs::path& dir) { return nlohmann::json::parse(test::readBytes(dir / "uniforms.json")); }

const nlohmann::json& programNamed(const nlohmann::json& doc, const std::string& name) {
    for (const auto& p : doc.at("programs"))
        if (p.at("name") == name) return p;
    throw std::runtime_error("no program " + name);
}

const nlohmann::json* uniformNamed(const nlohmann::json& program, const std::string& name) {
    for (const auto& u : program.at("uniforms"))
        if (u.at("name") == name) return &u;
    return nullptr;
}

TEST(ExportContents, UniformValuesHaveTheirTypesAndParametersTheirNodes) {
    test::TempDir dir;
    const fs::path out = exportTo(dir.path(), kMaterials + "waves.json");
    ASSERT_FALSE(out.empty());
    const nlohmann::json doc = manifest(out);
    EXPECT_EQ(doc.at("version"), 2);
    const auto& tess = programNamed(doc, "tessellated");
    const auto* surface = uniformNamed(tess, "u_surface");
    ASSERT_TRUE(surface);
    EXPECT_TRUE(surface->at("value").is_number_integer()) << *surface;
    const auto* patches = uniformNamed(tess, "u_patchCount");
    ASSERT_TRUE(patches);
    EXPECT_EQ(patches->at("role"), "host");
    EXPECT_TRUE(patches->at("value").is_array() && patches->at("value")[0].is_number_integer()) << *patches;
    const auto* normalMap = uniformNamed(tess, "u_normalMap");
    ASSERT_TRUE(normalMap);
    EXPECT_EQ(normalMap->at("role"), "sampler");
    EXPECT_EQ(normalMap->at("value"), 1);
    const auto* vp = uniformNamed(tess, "u_viewProjection");
    ASSERT_TRUE(vp);
    EXPECT_EQ(vp->at("type"), "mat4");
    EXPECT_EQ(vp->at("value").size(), 16u);
    const auto* light = uniformNamed(tess, "u_lightDirection");
    ASSERT_TRUE(light);
    EXPECT_EQ(light->at("value").size(), 3u);
    EXPECT_TRUE(light->at("value")[0].is_number_float());

    // The exposed "wave height" (node 8, a parameter node): its name, range and default.
    bool found = false;
    for (const auto& p : doc.at("parameters"))
        if (p.at("node") == 8 && p.at("parameter") == "value") {
            found = true;
            EXPECT_EQ(p.at("label"), "wave height");
            EXPECT_EQ(p.at("nodeType"), "parameter");
            EXPECT_DOUBLE_EQ(p.at("value").get<double>(), 0.02);
            EXPECT_DOUBLE_EQ(p.at("min").get<double>(), 0.0);
            EXPECT_DOUBLE_EQ(p.at("max").get<double>(), 0.1);
            EXPECT_DOUBLE_EQ(p.at("default").get<double>(), 0.02) << "an exposed parameter's default is the preset's value";
            EXPECT_TRUE(uniformNamed(tess, p.at("uniform").get<std::string>())) << "the parameter's uniform is in the program's list";
        }
    EXPECT_TRUE(found) << doc.at("parameters");
    // Host uniforms: matrices column-major, the aspect of --size.
    EXPECT_NE(doc.at("conventions").at("matrices").get<std::string>().find("column-major"), std::string::npos);
    EXPECT_EQ(doc.at("size"), nlohmann::json::array({800, 600}));
}

TEST(ExportContents, SizeSetsTheAspectOfTheViewProjection) {
    test::TempDir a, b;
    const fs::path wide = exportTo(a.path(), kMaterials + "marble.json", "--size 400x100");
    const fs::path square = exportTo(b.path(), kMaterials + "marble.json", "--size 100x100");
    ASSERT_FALSE(wide.empty());
    ASSERT_FALSE(square.empty());
    const auto w = uniformNamed(programNamed(manifest(wide), "pom"), "u_viewProjection")->at("value");
    const auto s = uniformNamed(programNamed(manifest(square), "pom"), "u_viewProjection")->at("value");
    // Column-major: element 0 is P[0][0] · V[0][0]…; P[0][0] = P[1][1] / aspect, so column 1 row 1 over column 0 row 0 differ by 4.
    EXPECT_NEAR(s.at(0).get<double>() / w.at(0).get<double>(), 4.0, 1e-4);
    EXPECT_DOUBLE_EQ(s.at(5).get<double>(), w.at(5).get<double>());
}

TEST(ExportContents, PomHeightRangeIsTheBakesRange) {
    test::TempDir dir;
    const fs::path out = exportTo(dir.path(), kMaterials + "rock.json");
    ASSERT_FALSE(out.empty());
    const auto bake = test::runShell(relevoCommand("bake " + shellQuote(kMaterials + "rock.json") + " --size 64 -o " +
                                                   shellQuote((dir.path() / "h.png").string())));
    ASSERT_EQ(bake.exitCode, 0) << bake.out;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(bake.out, m, std::regex(R"(height range: (\S+) (\S+))"))) << bake.out;
    const nlohmann::json doc = manifest(out);
    const auto range = uniformNamed(programNamed(doc, "pom"), "u_heightRange")->at("value");
    EXPECT_NEAR(range[0].get<double>(), std::stod(m[1].str()), 1e-7);
    EXPECT_NEAR(range[1].get<double>(), std::stod(m[2].str()), 1e-7);
    EXPECT_LT(range[0].get<double>(), range[1].get<double>());
    EXPECT_EQ(doc.at("maps").at("heightRange"), range);
    for (const char* f : {"height.png", "height.exr", "normal.png", "normal.exr"}) EXPECT_TRUE(fs::exists(out / f)) << f;
    const auto height = readPng((out / "height.png").string());  // 1 channel: readPng wants 4, so read the spec instead
    auto in = OIIO::ImageInput::open((out / "height.png").string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT16);
    EXPECT_EQ(in->spec().width, 64);
    auto exr = OIIO::ImageInput::open((out / "height.exr").string());
    ASSERT_TRUE(exr);
    EXPECT_EQ(exr->spec().format, OIIO::TypeDesc::FLOAT);
    (void)height;
}

// Every exported text file, for the citation and #line checks.
std::vector<fs::path> textFiles(const fs::path& dir) {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        const std::string ext = e.path().extension().string();
        if (e.is_regular_file() && ext != ".png" && ext != ".exr") files.push_back(e.path());
    }
    return files;
}

TEST(ExportContents, NoExportedFileCitesRelevosOwnFiles) {
    const std::regex cited(R"(\.glsl\b|docs/|core/|app/|shaders/)");
    int checked = 0;
    for (const auto& preset : shippedPresets()) {
        test::TempDir dir;
        const fs::path out = exportTo(dir.path(), preset.string());
        ASSERT_FALSE(out.empty());
        for (const fs::path& file : textFiles(out)) {
            // material.glsl is the export's own file: its name may be mentioned.
            const std::string text = std::regex_replace(test::readBytes(file), std::regex(R"(material\.glsl)"), "material-library");
            std::smatch m;
            EXPECT_FALSE(std::regex_search(text, m, cited))
                << preset.filename() << " " << file.filename() << " cites '" << m.str() << "' in: "
                << text.substr(static_cast<std::size_t>(std::max<long>(0, m.position() - 80)), 160);
            EXPECT_EQ(text.find("#pragma relevo"), std::string::npos) << file;
            EXPECT_EQ(text.find("#line"), std::string::npos) << file << ": #line without --line-directives";
            ++checked;
        }
    }
    EXPECT_GT(checked, 100);
}

TEST(ExportContents, LineDirectivesAppearOnlyWhenAsked) {
    test::TempDir dir;
    const fs::path out = exportTo(dir.path(), kMaterials + "marble.json", "--line-directives");
    ASSERT_FALSE(out.empty());
    const std::string tese = test::readBytes(out / "tessellated.tese");
    EXPECT_NE(tese.find("\n#line "), std::string::npos);
    EXPECT_EQ(tese.rfind("#version 450", 0), 0u) << "#version stays first";
    // The programs still compile with them.
    const std::string validator = RELEVO_GLSLANG_VALIDATOR;
    ASSERT_FALSE(validator.empty()) << "glslangValidator not found (Debian: glslang-tools)";
    std::string files;
    for (const char* f : {"tessellated.vert", "tessellated.tesc", "tessellated.tese", "tessellated.frag"}) files += " " + shellQuote((out / f).string());
    auto r = test::runShell(shellQuote(validator) + " -l" + files);
    EXPECT_EQ(r.exitCode, 0) << r.out;
}

TEST(ExportContents, MaterialLibraryCompilesInAShaderOfOurOwn) {
    const std::string validator = RELEVO_GLSLANG_VALIDATOR;
    ASSERT_FALSE(validator.empty()) << "glslangValidator not found (Debian: glslang-tools)";
    for (const char* preset : {"marble.json", "waves.json", "brick_wall.json", "alien_crystal.json"}) {
        if (!fs::exists(kMaterials + preset)) continue;
        test::TempDir dir;
        const fs::path out = exportTo(dir.path(), kMaterials + preset);
        ASSERT_FALSE(out.empty());
        const std::string library = test::readBytes(out / "material.glsl");
        EXPECT_EQ(library.find("void main"), std::string::npos) << preset;
        EXPECT_EQ(library.find("sampler2D relevo_noiseTable"), std::string::npos) << preset << ": needs no noise texture";
        // A vertex shader that displaces a point with the material and colours it.
        const std::string shader = "#version 450 core\n" + library +
                                   "layout(location = 0) in vec3 position;\nlayout(location = 1) in vec2 uv;\n"
                                   "out vec3 colour;\nvoid main() {\n"
                                   "    vec3 n = normalize(position);\n"
                                   "    float h = relevo_displacement(position, uv, n);\n"
                                   "    vec3 jet = relevo_displacementJet(mat3(position, vec3(1, 0, 0), vec3(0, 1, 0)), mat3x2(uv, vec2(1, 0), vec2(0, 1)), mat3(n, vec3(0), vec3(0)));\n"
                                   "    colour = relevo_baseColor(position, uv, n) + jet;\n"
                                   "    gl_Position = vec4(position + h * n, 1.0);\n}\n";
        const fs::path file = dir.path() / "own.vert";
        test::writeBytes(file, shader);
        auto r = test::runShell(shellQuote(validator) + " " + shellQuote(file.string()));
        EXPECT_EQ(r.exitCode, 0) << preset << ": " << r.out;
    }
}

TEST(ExportContents, APresetsImageIsCopiedAndDescribed) {
    test::TempDir dir;
    // A preset reading an image beside it (an 8 x 4 RGB PNG), as a height.
    {
        auto output = OIIO::ImageOutput::create((dir.path() / "bumps.png").string());
        ASSERT_TRUE(output);
        std::vector<unsigned char> pixels(8 * 4 * 3);
        for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<unsigned char>(i * 7 % 256);
        ASSERT_TRUE(output->open((dir.path() / "bumps.png").string(), OIIO::ImageSpec(8, 4, 3, OIIO::TypeDesc::UINT8)));
        ASSERT_TRUE(output->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
        ASSERT_TRUE(output->close());
    }
    const std::string preset = R"({"format": "relevo-material", "version": 1,
      "nodes": [{"id": 1, "type": "image_height", "params": {"path": "bumps.png", "channel": "g"}},
                {"id": 2, "type": "output"}],
      "links": [{"from": {"node": 1, "pin": "out"}, "to": {"node": 2, "pin": "displacement"}}],
      "settings": {"surface": "plane", "heightScale": 0.1}})";
    test::writeBytes(dir.path() / "image.json", preset);
    const fs::path out = exportTo(dir.path(), (dir.path() / "image.json").string());
    ASSERT_FALSE(out.empty());
    EXPECT_EQ(test::readBytes(out / "images" / "bumps.png"), test::readBytes(dir.path() / "bumps.png"));
    const nlohmann::json doc = manifest(out);
    ASSERT_EQ(doc.at("images").size(), 1u) << doc.at("images");
    const auto& image = doc.at("images")[0];
    EXPECT_EQ(image.at("file"), "images/bumps.png");
    EXPECT_EQ(image.at("node"), 1);
    EXPECT_EQ(image.at("size"), nlohmann::json::array({8, 4}));
    EXPECT_EQ(image.at("channels"), 3);
    EXPECT_EQ(image.at("internalFormat"), "GL_RGB32F");
    EXPECT_EQ(image.at("channelRead"), 1);
    EXPECT_NE(image.at("rows").get<std::string>().find("v = 1"), std::string::npos);
    EXPECT_EQ(image.at("sampler").at("wrapS"), "GL_REPEAT");
    // Its sampler is in the programs' uniforms with its unit, and among the textures to bind.
    const auto* sampler = uniformNamed(programNamed(doc, "tessellated"), image.at("uniform").get<std::string>());
    ASSERT_TRUE(sampler);
    EXPECT_EQ(sampler->at("value"), image.at("unit"));
    // An export replacing this one (with its images folder) works.
    auto again = test::runShell(relevoCommand("export " + shellQuote((dir.path() / "image.json").string()) + " --bake-size 64 -o " +
                                              shellQuote(out.string())));
    EXPECT_EQ(again.exitCode, 0) << again.out;
}

// --mesh: mesh.bin holds exactly the vertices and indices uniforms.json describes, the mesh program's
// bounds and camera are the mesh's (not the surface's), and README.md gives the buffer's layout.
TEST(ExportContents, AMeshIsWrittenWithItsLayoutBoundsAndFraming) {
    test::TempDir dir;
    const fs::path out = exportTo(dir.path(), kMaterials + "waves.json", "--size 64x48 --mesh " + shellQuote(kMaterials + "meshes/vase.obj"));
    ASSERT_FALSE(out.empty());
    const nlohmann::json doc = manifest(out);
    ASSERT_TRUE(doc.contains("mesh")) << doc.dump(2).substr(0, 400);
    const auto& mesh = doc["mesh"];
    EXPECT_EQ(mesh.at("source"), "vase.obj");
    EXPECT_EQ(mesh.at("vertexStride"), 60);
    EXPECT_EQ(mesh.at("indexCount").get<std::size_t>(), 3 * mesh.at("triangleCount").get<std::size_t>());
    EXPECT_EQ(mesh.at("indexOffset").get<std::size_t>(), 60 * mesh.at("vertexCount").get<std::size_t>());
    const std::string bytes = test::readBytes(out / "mesh.bin");
    EXPECT_EQ(bytes.size(), mesh.at("indexOffset").get<std::size_t>() + 4 * mesh.at("indexCount").get<std::size_t>());
    // Every index names a vertex, and every position lies inside the unit sphere the mesh was fitted to.
    const std::size_t vertices = mesh.at("vertexCount");
    for (std::size_t i = 0; i < mesh.at("indexCount").get<std::size_t>(); ++i) {
        std::uint32_t index = 0;
        std::memcpy(&index, bytes.data() + mesh.at("indexOffset").get<std::size_t>() + 4 * i, 4);
        ASSERT_LT(index, vertices) << "index " << i;
    }
    for (std::size_t v = 0; v < vertices; ++v) {
        float p[3];
        std::memcpy(p, bytes.data() + 60 * v, sizeof p);
        ASSERT_LE(p[0] * p[0] + p[1] * p[1] + p[2] * p[2], 1.0f + 1e-4f) << "vertex " << v;
    }
    const auto& meshProgram = programNamed(doc, "mesh");
    EXPECT_EQ(meshProgram.at("draw").at("count"), mesh.at("indexCount"));
    const auto* meshBounds = uniformNamed(meshProgram, "u_heightBounds");
    const auto* surfaceBounds = uniformNamed(programNamed(doc, "tessellated"), "u_heightBounds");
    ASSERT_TRUE(meshBounds && surfaceBounds);
    const auto* meshView = uniformNamed(meshProgram, "u_viewProjection");
    const auto* surfaceView = uniformNamed(programNamed(doc, "tessellated"), "u_viewProjection");
    ASSERT_TRUE(meshView && surfaceView);
    EXPECT_NE(meshView->at("value"), surfaceView->at("value")) << "the mesh program's camera frames the mesh, not waves' plane";
    const std::string readme = test::readBytes(out / "README.md");
    EXPECT_NE(readme.find("`mesh.bin`"), std::string::npos);
    EXPECT_NE(readme.find("stride 60 bytes"), std::string::npos);
    // Without --mesh: no mesh.bin, no "mesh" entry.
    test::TempDir plain;
    const fs::path without = exportTo(plain.path(), kMaterials + "ridge.json", "--size 64x48");
    ASSERT_FALSE(without.empty());
    EXPECT_FALSE(fs::exists(without / "mesh.bin"));
    EXPECT_FALSE(manifest(without).contains("mesh"));
}

// A bad mesh stops the export before anything is written, with the mesh loader's located message.
TEST(ExportContents, ABadMeshWritesNothing) {
    test::TempDir dir;
    test::writeBytes(dir.path() / "broken.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
    const fs::path out = dir.path() / "export";
    auto r = test::runShell(relevoCommand("export " + shellQuote(kMaterials + "lumpy.json") + " --mesh " +
                                          shellQuote((dir.path() / "broken.obj").string()) + " -o " + shellQuote(out.string())));
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("broken.obj:3"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace relevo::export_test
