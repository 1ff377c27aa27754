// relevo render PRESET -o out.png: the tessellated and/or POM variant, headless, to an image file.
#include <filesystem>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/gpu_session.h"
#include "app/cli/mesh_option.h"
#include "app/cli/preset_io.h"
#include "app/cli/render_options.h"
#include "app/gl/gpu_timer.h"
#include "app/gl/render_target.h"
#include "core/atomic_file.h"
#include "core/environment_map.h"
#include "core/graph_builder.h"
#include "core/limits.h"

namespace relevo::cli {
namespace {

// Precomputed-map mode (the thesis's first method): the displacement is the height map itself.
void useHeightMap(Preset& preset, const std::string& heightMap) {
    Graph g;
    g.settings = preset.graph.settings;
    GraphBuilder b(g);
    const NodeId image = b.add("image_height");
    b.set(image, "path", ParamValue::makeString(heightMap));
    b.link(image, "out", b.add("output"), "displacement");
    preset.graph = std::move(g);
}

// Draws the variants side by side into one image and writes it; prints each one's GPU time.
int drawAndWrite(MaterialRenderer& renderer, const std::vector<ProgramKind>& variants, const RenderSettings& settings,
                 const OrbitCamera& camera, const std::array<int, 2>& size, const std::string& path, const std::string& out,
                 const AtomicWriteOptions& writeOptions) {
    Diagnostics diagnostics;
    auto target = gl::RenderTarget::create({size[0], size[1], {gl::ColorFormat::RGBA8}, gl::DepthFormat::Depth24});
    if (!target) {
        std::cerr << "relevo render: " << locatedMessage(target.error()) << "\n";
        return kBadInput;
    }
    target->bind();
    target->clear(glm::vec4(0.09f, 0.09f, 0.11f, 1.0f));
    const int width = size[0] / static_cast<int>(variants.size());
    for (std::size_t i = 0; i < variants.size(); ++i) {
        glViewport(static_cast<GLint>(i) * width, 0, width, size[1]);
        bool drawn = false;
        double ms = 0;
        const auto counts = gl::PipelineStatistics::measure([&] {
            ms = gl::GpuTimer::measure([&] {
                drawn = renderer.draw(variants[i], settings, camera, double(width) / size[1], diagnostics);
            });
        });
        if (!drawn) {
            printDiagnostics(diagnostics, path);
            return kBadInput;
        }
        std::cerr << programName(variants[i]) << ": " << ms << " ms GPU";
        if (counts) std::cerr << ", " << counts->primitivesGenerated << " triangles";
        std::cerr << "\n";
    }
    ImagePixels image{size[0], size[1], 4, {}};
    const std::vector<std::uint8_t> rgba = target->readPixelsRGBA8();
    image.data.reserve(rgba.size());
    for (std::uint8_t v : rgba) image.data.push_back(v / 255.0f);
    if (Status written = writeImage(out, image, 8, writeOptions); !written) {
        std::cerr << locatedMessage(written.error()) << "\n";
        return kBadInput;
    }
    std::cout << out << "\n";
    return kOk;
}

// --environment FILE|default (the shipped materials/environments/default.hdr), its strength and rotation: the
// map uploaded and its light in settings. False, with the error printed, when it cannot be used.
bool useEnvironment(const Args& args, OiioImageLoader& images, MaterialRenderer& renderer, RenderSettings& settings) {
    const auto file = args.value("--environment");
    const auto strength = args.number("--environment-strength");
    const auto rotation = args.number("--environment-rotation");
    if (!file) {
        if (strength || rotation) throw UsageError{"--environment-strength and --environment-rotation need --environment FILE"};
        return true;
    }
    if (strength && !(*strength >= 0.0 && *strength <= 1000.0)) throw UsageError{"--environment-strength: a number in [0, 1000]"};
    if (rotation && !(*rotation >= -360.0 && *rotation <= 360.0)) throw UsageError{"--environment-rotation: degrees in [-360, 360]"};
    const std::string path = *file == "default" ? materialsDir() + "/environments/default.hdr" : std::filesystem::absolute(*file).string();
    Result<std::shared_ptr<const EnvironmentMap>> map = loadEnvironmentMap(images, path);
    Status uploaded = map ? renderer.setEnvironment(*map) : Status(map.error());
    if (!uploaded) {
        std::cerr << "relevo render: " << locatedMessage(uploaded.error()) << "\n";
        return false;
    }
    settings.environment = environmentLighting(**map, strength.value_or(1.0));
    settings.environment.rotationDegrees = rotation.value_or(0.0);
    return true;
}

}  // namespace

int runRender(const std::vector<std::string>& argv) {
    auto flags = renderValueFlags();
    flags.insert({"-o", "--variant", "--size", "--bake-size", "--height-map", "--normal-map", "--mesh", "--environment", "--environment-strength", "--environment-rotation", kPathFlag});
    auto switches = renderSwitches();
    switches.insert("--force");
    Args args(argv, flags, switches);
    const std::string path = args.positional(0, "PRESET");
    args.expectPositionals(1);
    const auto out = args.value("-o");
    if (!out) throw UsageError{"missing -o out.png"};
    std::string variant = args.choice("--variant", {"tess", "pom", "both"}, "both");
    const int bakeSize = args.integer("--bake-size", 16, limits::kBakeSize).value_or(1024);
    const auto heightMap = args.value("--height-map");
    const auto normalMap = args.value("--normal-map");
    const AtomicWriteOptions writeOptions{.force = args.has("--force")};
    // A target that would be refused is refused before minutes of GPU work.
    if (Status refusal = replaceRefusal(*out, writeOptions); !refusal) {
        std::cerr << locatedMessage(refusal.error()) << "\n";
        return kBadInput;
    }

    auto preset = loadValidPreset(path);
    if (!preset) return kBadInput;
    auto mesh = meshFrom(args, *preset, path);
    if (!mesh) {
        std::cerr << locatedMessage(mesh.error()) << "\n";
        return kBadInput;
    }
    if (*mesh) {
        if (variant == "pom") throw UsageError{"POM draws the parametric surfaces only; with a mesh use --variant tess"};
        variant = "tess";
    }
    const auto size = args.size("--size", 16, 8192).value_or(std::array<int, 2>{variant == "both" ? 1600 : 800, 600});
    if (heightMap) useHeightMap(*preset, std::filesystem::absolute(*heightMap).string());
    RenderSettings settings = renderSettingsFrom(args, preset->graph.settings);
    // A --height-map graph is made here, not read from PRESET: its diagnostics have no pointer into it.
    auto session = GpuSession::open(*preset, path, evaluationPathFrom(args), !heightMap);
    if (!session) return kBadInput;
    MaterialRenderer& renderer = *session->renderer;
    if (!useEnvironment(args, *session->images, renderer, settings)) return kBadInput;

    Diagnostics diagnostics;
    if (*mesh) {
        if (Status uploaded = renderer.setMesh(*mesh); !uploaded) {
            std::cerr << locatedMessage(uploaded.error()) << "\n";
            return kBadInput;
        }
        applyDisplacementBounds(settings, renderer.meshDisplacementBounds());  // for the framing
        return drawAndWrite(renderer, {ProgramKind::Mesh}, settings, cameraFrom(args, settings, true), size, path, *out, writeOptions);
    }
    auto baked = renderer.bake(bakeSize, settings, diagnostics);
    printDiagnostics(diagnostics, path);  // a successful bake's warnings too (non-finite texels repaired)
    if (!baked) return kBadInput;
    diagnostics.clear();
    settings.heightRange = {baked->hmin, baked->hmax};
    applyDisplacementBounds(settings, renderer.displacementBounds(settings.surface, settings.shape));  // for the framing
    if (normalMap) {
        auto normals = session->images->load(std::filesystem::absolute(*normalMap).string());
        if (!normals) {
            std::cerr << locatedMessage(normals.error()) << "\n";
            return kBadInput;
        }
        renderer.setMaps(baked->heightPixels(), (*normals)->pixels());
        if (!args.value("--normals")) settings.normalSource = NormalSource::NormalMap;
    }
    std::vector<ProgramKind> variants;
    if (variant != "pom") variants.push_back(ProgramKind::Tessellated);
    if (variant != "tess") variants.push_back(ProgramKind::Pom);
    return drawAndWrite(renderer, variants, settings, cameraFrom(args, settings), size, path, *out, writeOptions);
}

}  // namespace relevo::cli
