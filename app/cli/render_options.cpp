// Parsing of the drawing options shared by the GPU commands.
#include "app/cli/render_options.h"

#include "app/render/material_export.h"

#include <cmath>

#include "core/limits.h"

namespace relevo::cli {

std::set<std::string> renderValueFlags() {
    return {"--surface", "--tess", "--pixels-per-edge", "--patches", "--refine", "--pom-tess", "--spacing", "--height-scale", "--pom-samples", "--pom-source",
            "--normals", "--light", "--shading", "--camera"};
}
std::set<std::string> renderSwitches() { return {"--soft-shadows"}; }

const char* kRenderOptionsHelp =
    "drawing options (defaults from the preset's settings):\n"
    "  --surface sphere|cylinder|torus|plane\n"
    "  --tess adaptive|N     adaptive levels from each edge's size on screen (with patch culling), or\n"
    "                        the thesis's uniform level N, 1..64, on every patch (one patch by default)\n"
    "  --pixels-per-edge P   adaptive: target triangle edge on screen in pixels (default 6)\n"
    "  --patches UxV         the surface as U × V patches, 1..128 each (adaptive default per surface)\n"
    "  --refine N            tessellated variant: Newton steps per pixel onto the true surface, 0..4\n"
    "                        (default 2 in adaptive mode, 0 in the thesis's)\n"
    "  --pom-tess N          uniform mode: tessellation level of the POM variant (default 16, as the thesis)\n"
    "  --spacing equal|fractional_even|fractional_odd\n"
    "  --height-scale H      displacement scale\n"
    "  --pom-samples MIN,MAX POM linear-search sample range (default 8,50)\n"
    "  --pom-source baked|graph   POM height from the baked texture or the graph at every step\n"
    "  --soft-shadows        POM soft self-shadowing\n"
    "  --normals analytic|differences|map  per-pixel normals: exact from the graph's derivatives (default),\n"
    "                        the thesis's finite differences, or the baked normal map\n"
    "  --light x,y,z         direction towards the light\n"
    "  --shading lit|normals\n"
    "  --camera az,el,dist   orbit camera in degrees and object units (default: framed)\n";

RenderSettings renderSettingsFrom(const Args& args, const MaterialSettings& material) {
    RenderSettings s = renderSettingsFor(material);
    const std::string surface = args.choice("--surface", surfaceNames(), std::string(surfaceName(s.surface)));
    parseSurface(surface, s.surface);
    if (auto tess = args.value("--tess")) {
        if (*tess == "adaptive") {
            useTessMode(s, TessMode::Adaptive);
        } else {
            useTessMode(s, TessMode::Uniform);
            s.tessInner = s.tessOuter = *args.integer("--tess", 1, limits::kTessLevel);
        }
    }
    if (auto p = args.number("--pixels-per-edge")) {
        if (!(*p >= limits::kMinPixelsPerEdge && *p <= limits::kMaxPixelsPerEdge))
            throw UsageError{"--pixels-per-edge expects a number in [0.5, 256]"};
        s.pixelsPerEdge = *p;
    }
    if (auto grid = args.size("--patches", 1, limits::kPatchesPerSide)) s.patches = *grid;
    if (auto steps = args.integer("--refine", 0, 4)) s.refineSteps = *steps;
    if (auto t = args.integer("--pom-tess", 1, limits::kTessLevel)) s.pomTessLevel = *t;
    if (args.value("--spacing")) {
        const std::string spacing = args.choice("--spacing", {"equal", "fractional_even", "fractional_odd"}, "equal");
        s.spacing = spacing == "fractional_even" ? TessSpacing::FractionalEven
                    : spacing == "fractional_odd" ? TessSpacing::FractionalOdd
                                                  : TessSpacing::Equal;
    }
    if (auto h = args.number("--height-scale")) {
        if (*h < 0 || *h > limits::kHeightScale) throw UsageError{"--height-scale expects a number in [0, 100]"};
        s.heightScale = *h;
    }
    if (auto samples = args.numbers("--pom-samples", 2)) {
        const double lo = (*samples)[0], hi = (*samples)[1];
        if (lo < 1 || hi > limits::kPomSamples || lo > hi || lo != std::floor(lo) || hi != std::floor(hi))
            throw UsageError{"--pom-samples expects MIN,MAX integers with 1 ≤ MIN ≤ MAX ≤ 256"};
        s.pomMinSamples = static_cast<int>(lo);
        s.pomMaxSamples = static_cast<int>(hi);
    }
    if (args.has("--soft-shadows")) s.pomSoftShadows = true;
    if (args.choice("--pom-source", {"baked", "graph"}, "baked") == "graph") s.pomHeightSource = PomHeightSource::Graph;
    const std::string normals = args.choice("--normals", {"analytic", "differences", "map"}, "analytic");
    s.normalSource = normals == "map"           ? NormalSource::NormalMap
                     : normals == "differences" ? NormalSource::FiniteDifferences
                                                : NormalSource::Analytic;
    if (auto l = args.numbers("--light", 3)) {
        if ((*l)[0] == 0 && (*l)[1] == 0 && (*l)[2] == 0) throw UsageError{"--light must not be 0,0,0"};
        s.lightDirection = {(*l)[0], (*l)[1], (*l)[2]};
    }
    if (args.choice("--shading", {"lit", "normals"}, "lit") == "normals") s.shading = Shading::Normals;
    return s;
}

OrbitCamera cameraFrom(const Args& args, const RenderSettings& settings, bool mesh) {
    OrbitCamera camera;
    if (auto c = args.numbers("--camera", 3)) {
        if ((*c)[2] <= 0 || (*c)[2] > 1e4) throw UsageError{"--camera distance must be in (0, 10000]"};
        camera.azimuthDegrees = (*c)[0];
        camera.elevationDegrees = std::clamp((*c)[1], -90.0, 90.0);
        camera.distance = (*c)[2];
        return camera;
    }
    return defaultExportCamera(settings, mesh);
}

}  // namespace relevo::cli
