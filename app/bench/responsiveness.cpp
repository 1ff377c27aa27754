// Editor responsiveness: timed with steady_clock around the work plus glFinish (the frame is on
// screen when the GPU is done), median of distinct edits so no program comes from a cache.
#include "app/bench/responsiveness.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/bench/memory_image_loader.h"
#include "app/gl/headless_context.h"
#include "app/gl/render_target.h"
#include "app/render/material_renderer.h"
#include "core/atomic_file.h"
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

// n noise nodes of the four noise types in turn, summed by a chain of adds (issue #13's 64-node graph).
Graph summedNoise(int n) {
    static const char* const kTypes[] = {"noise", "fbm", "turbulence", "ridged_multifractal"};
    Graph g;
    NodeId sum = g.addNode(kTypes[0]);
    for (int i = 1; i < n; ++i) {
        const NodeId add = g.addNode("add");
        g.links.push_back({{sum, "out"}, {add, "a"}});
        g.links.push_back({{g.addNode(kTypes[i % 4]), "out"}, {add, "b"}});
        sum = add;
    }
    g.links.push_back({{sum, "out"}, {g.addNode("output"), "displacement"}});
    return g;
}

struct Row {
    std::string measure, what;
    Stat stat;
};

}  // namespace

namespace {

// One render thread's context, its target and its renderer, released in that context.
struct Side {
    std::unique_ptr<gl::HeadlessContext> context;
    std::optional<gl::RenderTarget> target;
    std::unique_ptr<MaterialRenderer> renderer;
    Side() = default;
    Side(const Side&) = delete;
    Side& operator=(const Side&) = delete;
    ~Side() {
        if (!context) return;
        context->makeCurrent();
        renderer.reset();
        target.reset();
    }
};

}  // namespace

int runResponsiveness(const ResponsivenessOptions& o, std::ostream& out, std::ostream& log) {
    // Mesa's and NVIDIA's on-disk shader caches (and ours) would turn a rerun's compiles into cache
    // hits: on the H200, a second run's structural edits compiled in 22 ms instead of 1 034.
    ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
    ::setenv("MESA_GLSL_CACHE_DISABLE", "true", 0);
    ::setenv("__GL_SHADER_DISK_CACHE", "0", 0);
    ::setenv("RELEVO_PROGRAM_CACHE", "off", 0);
    // Two contexts, one per renderer, as the editor's interpreter and compiler render threads have
    // (app/editor/preview_panel.h). In one shared context each renderer's draws change the driver
    // state the other's programs were built for: llvmpipe then recompiled every interpreter program
    // (0.8 s) at the first structural edit after the generated programs had drawn, which the editor,
    // whose interpreter context never draws them, does not see.
    Side interpreterSide, compilerSide;
    for (Side* side : {&compilerSide, &interpreterSide}) {  // the interpreter's is current afterwards
        auto created = gl::HeadlessContext::create();
        if (!created) {
            log << "relevo bench: cannot create an OpenGL 4.5 context: " << created.error().message << "\n";
            return 1;
        }
        side->context = std::move(*created);
        auto target = gl::RenderTarget::create({o.width, o.height, {gl::ColorFormat::RGBA8}, gl::DepthFormat::Depth24});
        if (!target) {
            log << "relevo bench: " << target.error().message << "\n";
            return 1;
        }
        side->target = std::move(*target);
    }
    const gl::HeadlessContext* context = interpreterSide.context.get();
    auto loadGraph = [&](const char* name) -> std::optional<Graph> {
        PresetLoad load = loadPresetFile((std::filesystem::path(o.presetsDir) / name).string());
        if (!load.preset) {
            log << "relevo bench: cannot load " << name << " from " << o.presetsDir << "\n";
            return std::nullopt;
        }
        Graph g = load.preset->graph;
        g.settings.surface = SurfaceKind::Torus;
        return g;
    };
    const std::optional<Graph> marble = loadGraph("marble.json");
    if (!marble) return 1;
    MemoryImageLoader images;
    compilerSide.context->makeCurrent();
    compilerSide.renderer = std::make_unique<MaterialRenderer>(&images, o.presetsDir, context->maxTessGenLevel());
    interpreterSide.context->makeCurrent();
    interpreterSide.renderer = std::make_unique<MaterialRenderer>(&images, o.presetsDir, context->maxTessGenLevel());
    MaterialRenderer& specialised = *compilerSide.renderer;
    MaterialRenderer& interpreted = *interpreterSide.renderer;
    // Makes r's context current (the compiler's for any renderer but the interpreter) and returns its
    // render target.
    auto use = [&](const MaterialRenderer& r) -> gl::RenderTarget& {
        Side& side = &r == &interpreted ? interpreterSide : compilerSide;
        side.context->makeCurrent();
        return *side.target;
    };
    interpreted.setEvaluationPath(EvaluationPath::Interpreted);
    const RenderSettings settings = renderSettingsFor(marble->settings);
    OrbitCamera camera;
    camera.distance = framingDistance(surfaceMaxExtent(settings.surface, settings.shape) * 1.1, camera.fovYDegrees, 0.85);
    const double aspect = double(o.width) / o.height;
    Diagnostics d;

    // One preview frame as the editor draws it: bake (POM heights), tessellated, POM (bake: false,
    // the draws alone).
    const int bakeSize = o.quick ? 64 : 256, edits = o.quick ? 2 : o.edits, framesPerMaterial = o.quick ? 2 : 10;
    auto frame = [&](MaterialRenderer& r, const Graph& g, bool bake = true) {
        gl::RenderTarget& target = use(r);
        RenderSettings s = renderSettingsFor(g.settings);
        if (bake)  // as the preview bakes: heights alone unless the normals come from the map
            if (auto maps = r.bake(bakeSize, s, d, !MaterialRenderer::heightsSuffice(s))) s.heightRange = {maps->hmin, maps->hmax};
        target.bind();
        target.clear(glm::vec4(0.1f));
        bool ok = r.draw(ProgramKind::Tessellated, s, camera, aspect, d);
        target.clear(glm::vec4(0.1f));
        ok = r.draw(ProgramKind::Pom, s, camera, aspect, d) && ok;
        glFinish();
        return ok;
    };
    std::vector<Row> rows;
    auto row = [&](std::string measure, std::string what, std::vector<double> v) { rows.push_back({std::move(measure), std::move(what), stat(std::move(v))}); };

    // The interpreter's programs compile once per driver (the editor's first frame ever, then Mesa's
    // and Relevo's program caches): reported apart, not part of any edit below.
    use(interpreted);
    auto t0 = Clock::now();
    if (!interpreted.setGraph(*marble, d) || !frame(interpreted, *marble)) {
        log << "relevo bench: the marble does not draw through the interpreter\n";
        return 1;
    }
    row("interpreter_first_compile", "the interpreter's programs: compile, link and first frame (once per driver)", {msSince(t0)});
    use(specialised);
    if (!specialised.setGraph(*marble, d) || !frame(specialised, *marble)) {
        log << "relevo bench: the marble does not draw\n";
        return 1;
    }

    // Structural edits: node 5 and 8 (marble's adds) swapped through binary types, each source new.
    static const char* types[] = {"add", "subtract", "multiply", "max", "min"};
    std::vector<Graph> structures;
    for (int i = 0; i < 5 && static_cast<int>(structures.size()) < edits; ++i)
        for (int k = 0; k < 5 && static_cast<int>(structures.size()) < edits; ++k) {
            if (i == 0 && k == 0) continue;  // the marble itself
            Graph g = *marble;
            g.findNode(5)->type = types[i];
            g.findNode(8)->type = types[k];
            structures.push_back(std::move(g));
        }
    std::vector<double> firstFrame, specialisedFrame, generate;
    for (const Graph& g : structures) {
        use(interpreted);
        t0 = Clock::now();
        if (!interpreted.setGraph(g, d)) continue;
        frame(interpreted, g);
        firstFrame.push_back(msSince(t0));
        use(specialised);
        t0 = Clock::now();
        specialised.setGraph(g, d);
        generate.push_back(msSince(t0));
        frame(specialised, g);
        specialisedFrame.push_back(msSince(t0));
        log << "structural edit " << firstFrame.size() << ": interpreted " << firstFrame.back() << " ms, specialised "
            << specialisedFrame.back() << " ms\n";
    }
    row("structural_first_frame", "structural edit → both viewports, interpreter (setGraph + bake 256² + two draws)", firstFrame);
    row("structural_specialised", "structural edit → both viewports, generated programs (+ compile + link + first draws)",
        specialisedFrame);
    row("structural_generate", "  of which validate + generate + lower (setGraph)", generate);

    // Parameter edits: constant #10's value; same source, so only uniforms, the bake and the draws.
    for (MaterialRenderer* r : {&specialised, &interpreted}) {
        use(*r);
        r->setGraph(*marble, d);
        frame(*r, *marble);
        std::vector<double> parameter;
        for (int i = 0; i < edits; ++i) {
            Graph g = *marble;
            g.findNode(10)->params["value"] = ParamValue::makeFloat(0.02 + 0.01 * i);
            t0 = Clock::now();
            r->setGraph(g, d);
            frame(*r, g);
            parameter.push_back(msSince(t0));
        }
        if (r == &specialised) row("parameter_frame", "parameter edit → both viewports, generated programs (uniforms + bake + draws)", parameter);
        else row("parameter_frame_interpreted", "parameter edit → both viewports, interpreter", parameter);
    }

    // Codegen for 200 nodes: validate + generateMaterial + assembleProgram (tess, POM, bake).
    std::vector<double> codegen;
    for (int i = 0; i < 20; ++i) {
        const Graph g = generatedGraph(i);
        t0 = Clock::now();
        const ValidatedGraph v = validate(g);
        if (!v.ok) {
            log << "relevo bench: the generated 200-node graph is invalid\n";
            return 1;
        }
        const MaterialGlsl m = generateMaterial(g, v);
        for (ProgramKind k : {ProgramKind::Tessellated, ProgramKind::Pom, ProgramKind::Bake}) (void)assembleProgram(k, m, TessSpacing::Equal);
        codegen.push_back(msSince(t0));
    }
    row("codegen_200", "codegen, 200-node graph (validate + generate + assemble 3 programs)", codegen);

    // Node previews of the 200-node graph: every node's output over 32² points, through the interpreter.
    std::vector<double> previews;
    for (int variant = 0; variant < 3; ++variant) {
        const Graph g = generatedGraph(variant);
        std::vector<SurfacePoint> points(32 * 32);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const double u = (double(i % 32) + 0.5) / 32, v = (double(i / 32) + 0.5) / 32;
            const SurfaceFrame f = evaluateSurface(SurfaceKind::Plane, u, v);
            points[i] = {f.position, {u, v}, f.normal};
        }
        use(interpreted);
        t0 = Clock::now();
        interpreted.setGraph(g, d);
        interpreted.evaluateNodes(points, d);                        // every node but the output, one pass
        interpreted.evaluate(points, std::nullopt, d);               // the output node's preview
        previews.push_back(msSince(t0));
    }
    row("node_previews_200", "node previews of every node of a 200-node graph (32² points each, one traced interpreter pass)",
        previews);

    // The 64-noise-node graph of item 1, generated programs. Its compile: setGraph, a 16² bake and both
    // draws with the camera turned away from the surface, so every program compiles and links (Mesa
    // finishes compiling at the first draw) while the culled patches cost no shading — a draw in view,
    // even into 16² pixels, evaluates the graph at every tessellated vertex, seconds of llvmpipe's
    // time; then its first full frame, apart.
    {
        const Graph g = summedNoise(64);
        use(specialised);
        auto freshRenderer = std::make_unique<MaterialRenderer>(&images, o.presetsDir, context->maxTessGenLevel());
        MaterialRenderer& fresh = *freshRenderer;
        OrbitCamera away = camera;
        away.target = glm::vec3(1e4f, 0.0f, 0.0f);  // far beyond the far plane: every patch culled
        t0 = Clock::now();
        bool ok = fresh.setGraph(g, d);
        if (ok) {
            RenderSettings s = renderSettingsFor(g.settings);
            if (auto maps = fresh.bake(16, s, d)) s.heightRange = {maps->hmin, maps->hmax};
            use(fresh).bind();
            ok = fresh.draw(ProgramKind::Tessellated, s, away, aspect, d) && fresh.draw(ProgramKind::Pom, s, away, aspect, d);
            glFinish();
        }
        if (ok) {
            row("compile_64_noise", "64 summed noise nodes: compile + link of the tessellated, POM and bake programs (drawn culled)", {msSince(t0)});
            t0 = Clock::now();
            frame(fresh, g);
            row("frame_64_noise", "  then its first full frame (bake 256² + both viewports), generated programs", {msSince(t0)});
        } else {
            log << "relevo bench: the 64-noise-node graph does not draw\n";
        }
        use(fresh);
        freshRenderer.reset();  // in its own context
        use(interpreted);
        t0 = Clock::now();
        interpreted.setGraph(g, d);
        frame(interpreted, g);
        row("first_frame_64_noise", "the same graph's first frame (both viewports) through the interpreter", {msSince(t0)});
    }

    // Frame cost of each path for the thesis's materials: both viewports' draws, no bake.
    for (const char* name : {"lumpy", "marble", "ridge"}) {
        const std::optional<Graph> g = loadGraph((std::string(name) + ".json").c_str());
        if (!g) return 1;
        for (MaterialRenderer* r : {&specialised, &interpreted}) {
            use(*r);
            r->setGraph(*g, d);
            frame(*r, *g);  // compiles and bakes
            std::vector<double> frames;
            for (int i = 0; i < framesPerMaterial; ++i) {
                t0 = Clock::now();
                frame(*r, *g, false);
                frames.push_back(msSince(t0));
            }
            const bool interp = r == &interpreted;
            row(std::string("frame_") + name + (interp ? "_interpreted" : "_specialised"),
                std::string(name) + ": both viewports' draws, " + (interp ? "interpreter" : "generated programs"), frames);
        }
    }

    char date[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
    out << "Device: " << context->renderer() << " | " << context->version() << " | " << date << "\n";
    out << "Command: `" << o.commandLine << "` (" << o.width << "×" << o.height << " per viewport, torus)\n\n";
    out << "| measure | what | median ms | min | max | n |\n|---|---|---:|---:|---:|---:|\n";
    std::string csv = "measure,median_ms,min_ms,max_ms\n";
    for (const Row& r : rows) {
        char line[512];
        std::snprintf(line, sizeof line, "| %s | %s | %.1f | %.1f | %.1f | %zu |\n", r.measure.c_str(), r.what.c_str(), r.stat.median,
                      r.stat.min, r.stat.max, r.stat.n);
        out << line;
        std::snprintf(line, sizeof line, "%s,%.3f,%.3f,%.3f\n", r.measure.c_str(), r.stat.median, r.stat.min, r.stat.max);
        csv += line;
    }
    std::error_code ec;
    std::filesystem::create_directories(o.outDir, ec);
    const std::string path = (std::filesystem::path(o.outDir) / "editor.csv").string();
    if (Status written = writeFileAtomically(path, csv); !written) {
        log << "relevo bench: " << written.error().message << "\n";
        return 1;
    }
    log << "wrote " << path << "\n";
    return 0;
}

}  // namespace relevo::bench
