// Editor responsiveness: timed with steady_clock around the work plus glFinish (the frame is on
// screen when the GPU is done), median of distinct edits so no program comes from a cache.
#include "app/bench/responsiveness.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>

#include "app/bench/memory_image_loader.h"
#include "app/gl/headless_context.h"
#include "app/gl/render_target.h"
#include "app/render/material_renderer.h"
#include "core/glsl_generator.h"
#include "core/preset.h"
#include "core/surface.h"
#include "core/validate.h"

namespace relevo::bench {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

struct Stat {
    double median = 0, min = 0, max = 0;
    std::size_t n = 0;
};
Stat stat(std::vector<double> v) {
    Stat s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    s.n = v.size();
    s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    s.min = v.front();
    s.max = v.back();
    return s;
}

// 200 nodes: a constant and a chain of 198 binary math nodes (types cycling), into the output.
Graph generatedGraph(int variant) {
    static const char* types[] = {"add", "multiply", "max", "min", "subtract"};
    Graph g;
    const NodeId out = g.addNode("output");
    const NodeId c = g.addNode("constant");
    NodeId prev = g.addNode("position");
    const NodeId split = g.addNode("split");
    g.links.push_back({{prev, "out"}, {split, "v"}});
    prev = split;
    std::string pin = "x";
    for (int i = 0; i < 196; ++i) {
        const NodeId n = g.addNode(types[(i + variant) % 5]);
        g.links.push_back({{prev, pin}, {n, "a"}});
        g.links.push_back({{c, "out"}, {n, "b"}});
        prev = n;
        pin = "out";
    }
    g.links.push_back({{prev, pin}, {out, "displacement"}});
    return g;
}

}  // namespace

int runResponsiveness(const ResponsivenessOptions& o, std::ostream& out, std::ostream& log) {
    // Mesa's on-disk shader cache would turn a rerun's compiles into cache hits.
    ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
    ::setenv("MESA_GLSL_CACHE_DISABLE", "true", 0);
    ::setenv("RELEVO_PROGRAM_CACHE", "off", 0);  // and so would Relevo's program binary cache
    std::string error;
    auto context = gl::HeadlessContext::create(error);
    if (!context) {
        log << "relevo bench: cannot create an OpenGL 4.5 context: " << error << "\n";
        return 1;
    }
    PresetLoad load = loadPresetFile((std::filesystem::path(o.presetsDir) / "marble.json").string());
    if (!load.preset) {
        log << "relevo bench: cannot load marble.json from " << o.presetsDir << "\n";
        return 1;
    }
    auto target = gl::RenderTarget::create({o.width, o.height, {gl::ColorFormat::RGBA8}, gl::DepthFormat::Depth24}, &error);
    if (!target) {
        log << "relevo bench: " << error << "\n";
        return 1;
    }
    MemoryImageLoader images;
    MaterialRenderer renderer(&images, o.presetsDir, context->maxTessGenLevel());
    Graph graph = load.preset->graph;
    graph.settings.surface = SurfaceKind::Torus;
    RenderSettings settings = renderSettingsFor(graph.settings);
    OrbitCamera camera;
    camera.distance = framingDistance(surfaceMaxExtent(settings.surface, settings.shape) * 1.1, camera.fovYDegrees, 0.85);
    const double aspect = double(o.width) / o.height;
    Diagnostics d;

    // One preview frame as the editor draws it: bake (POM heights), tessellated, POM.
    auto frame = [&](const Graph& g) {
        RenderSettings s = renderSettingsFor(g.settings);
        if (auto maps = renderer.bake(256, s, d)) s.heightRange = {maps->hmin, maps->hmax};
        target->bind();
        target->clear(glm::vec4(0.1f));
        bool ok = renderer.draw(ProgramKind::Tessellated, s, camera, aspect, d);
        target->clear(glm::vec4(0.1f));
        ok = renderer.draw(ProgramKind::Pom, s, camera, aspect, d) && ok;
        glFinish();
        return ok;
    };
    if (!renderer.setGraph(graph, d) || !frame(graph)) {
        log << "relevo bench: the marble does not draw\n";
        return 1;
    }

    // Structural edits: node 5 and 8 (marble's adds) swapped through binary types, each source new.
    static const char* types[] = {"add", "subtract", "multiply", "max", "min"};
    std::vector<double> structural, structuralTess, generate;
    int made = 0;
    for (int i = 0; i < 5 && made < o.edits; ++i)
        for (int k = 0; k < 5 && made < o.edits; ++k) {
            if (i == 0 && k == 0) continue;  // the marble itself
            Graph g = graph;
            g.findNode(5)->type = types[i];
            g.findNode(8)->type = types[k];
            const auto t0 = Clock::now();
            if (!renderer.setGraph(g, d)) continue;
            generate.push_back(msSince(t0));
            // Tessellated alone: what the editor shows first.
            renderer.program(ProgramKind::Tessellated, programVariant(settings), d);
            target->bind();
            target->clear(glm::vec4(0.1f));
            renderer.draw(ProgramKind::Tessellated, settings, camera, aspect, d);
            glFinish();
            structuralTess.push_back(msSince(t0));
            renderer.program(ProgramKind::Bake, programVariant(settings), d);
            renderer.program(ProgramKind::Pom, programVariant(settings), d);
            frame(g);
            structural.push_back(msSince(t0));
            ++made;
            log << "structural edit " << made << ": " << structural.back() << " ms\n";
        }

    // Parameter edits: constant #10's value; same source, so only uniforms, the bake and the draws.
    renderer.setGraph(graph, d);
    frame(graph);
    std::vector<double> parameter;
    for (int i = 0; i < o.edits; ++i) {
        Graph g = graph;
        g.findNode(10)->params["value"] = ParamValue::makeFloat(0.02 + 0.01 * i);
        const auto t0 = Clock::now();
        renderer.setGraph(g, d);
        frame(g);
        parameter.push_back(msSince(t0));
    }

    // Codegen for 200 nodes: validate + generateMaterial + assembleProgram (tess, POM, bake).
    std::vector<double> codegen;
    for (int i = 0; i < 20; ++i) {
        const Graph g = generatedGraph(i);
        const auto t0 = Clock::now();
        const ValidatedGraph v = validate(g);
        if (!v.ok) {
            log << "relevo bench: the generated 200-node graph is invalid\n";
            return 1;
        }
        const MaterialGlsl m = generateMaterial(g, v);
        std::string e;
        for (ProgramKind k : {ProgramKind::Tessellated, ProgramKind::Pom, ProgramKind::Bake}) assembleProgram(k, m, TessSpacing::Equal, e);
        codegen.push_back(msSince(t0));
    }

    char date[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
    out << "Device: " << context->renderer() << " | " << context->version() << " | " << date << "\n";
    out << "Command: `" << o.commandLine << "` (" << o.width << "×" << o.height << " per viewport, torus, marble)\n\n";
    out << "| measurement | median ms | min | max | n |\n|---|---:|---:|---:|---:|\n";
    auto row = [&](const char* what, const Stat& s) {
        char line[256];
        std::snprintf(line, sizeof line, "| %s | %.1f | %.1f | %.1f | %zu |\n", what, s.median, s.min, s.max, s.n);
        out << line;
    };
    row("structural edit → first tessellated frame (generate + compile + link + draw)", stat(structuralTess));
    row("structural edit → both viewports (+ bake and POM programs, bake, POM draw)", stat(structural));
    row("  of which validate + generate (setGraph)", stat(generate));
    row("parameter edit → both viewports (uniforms + bake 256² + two draws)", stat(parameter));
    row("codegen, 200-node graph (validate + generate + assemble 3 programs)", stat(codegen));
    return 0;
}

}  // namespace relevo::bench
