// Running the benchmark cases: bakes, cameras, the timing loop and the statistics frame.
#include "app/bench/bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "app/bench/frame_pacer.h"
#include "app/bench/image_fidelity.h"
#include "app/bench/memory_image_loader.h"
#include "app/gl/gpu_timer.h"
#include "app/gl/headless_context.h"
#include "app/gl/render_target.h"
#include "app/render/material_renderer.h"
#include "core/atomic_file.h"
#include "core/graph_builder.h"
#include "core/preset.h"
#include "core/surface.h"

namespace relevo::bench {

double percentile(std::vector<double> values, double p) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(rank));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (values[hi] - values[lo]) * (rank - static_cast<double>(lo));
}

std::optional<double> CaseResult::fragmentsPerCoveredPixel() const {
    if (!fragmentInvocations || coveredPixels == 0) return std::nullopt;
    return double(*fragmentInvocations) / double(coveredPixels);
}

namespace {

struct MapSpec {
    const char* name;
    int size;
};
// The thesis's six maps and their sizes (Table 1).
constexpr MapSpec kMaps[] = {{"tiles", 128}, {"rocks", 128}, {"saint", 256}, {"parametric", 256}, {"wall", 512}, {"noise", 1024}};
constexpr const char* kMaterials[] = {"lumpy", "marble", "ridge"};
constexpr int kInstanceCounts[] = {1, 10, 100, 1000, 10000};
constexpr SurfaceKind kSurfaces[] = {SurfaceKind::Sphere, SurfaceKind::Cylinder, SurfaceKind::Torus};
constexpr int kTessLevel = 64;
constexpr int kPomTessLevel = 16;
constexpr double kFrameFraction = 0.85;  // the framed bounding sphere fills 85 % of the view's height
constexpr std::size_t kQueryRing = 64;

// Timer results above this are the llvmpipe scene-start bug (time since boot), not a frame. Zero is
// not a frame either: a draw of thousands of triangles takes time, and the NVIDIA driver was seen to
// report 0 for most frames of a case whose frames take over a second (ridge × 10000).
bool plausible(double ms, double wallMsTotal) { return std::isfinite(ms) && ms > 0.0 && ms <= wallMsTotal + 1000.0; }

class Runner {
public:
    Runner(const BenchOptions& o, std::ostream& log) : o_(o), log_(log) {}

    int run() {
        auto context = gl::HeadlessContext::create();
        if (!context) return fail("cannot create an OpenGL 4.5 context: " + context.error().message);
        context_ = std::move(*context);
        env_.vendor = context_->vendor();
        env_.renderer = context_->renderer();
        env_.version = context_->version();
        env_.platform = context_->platformName();
        env_.width = o_.width;
        env_.height = o_.height;
        env_.frames = o_.frames;
        env_.warmupFrames = o_.warmupFrames;
        env_.statistics = gl::PipelineStatistics::statisticsSupported();
        env_.commandLine = o_.commandLine;
        char date[64];
        const std::time_t now = std::time(nullptr);
        std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
        env_.date = date;
        log_ << "relevo bench: " << env_.renderer << " | " << env_.version << " | EGL " << env_.platform
             << " | pipeline statistics " << (env_.statistics ? "yes" : "no") << "\n";

        auto target = gl::RenderTarget::create({o_.width, o_.height, {gl::ColorFormat::RGBA8}, gl::DepthFormat::Depth24});
        if (!target)
            return fail("cannot create a " + std::to_string(o_.width) + "x" + std::to_string(o_.height) + " target: " + target.error().message);
        target_ = std::make_unique<gl::RenderTarget>(std::move(*target));
        // Bound once for the whole run: a framebuffer change would start a new llvmpipe scene.
        target_->bind();
        renderer_ = std::make_unique<MaterialRenderer>(&images_, o_.presetsDir, context_->maxTessGenLevel());
        renderer_->setNoiseLookup(o_.noiseLookup);
        renderer_->setEvaluationPath(o_.interpreted ? EvaluationPath::Interpreted : EvaluationPath::Specialised);
        queries_.resize(kQueryRing);
        glGenQueries(static_cast<GLsizei>(kQueryRing), queries_.data());

        std::error_code ec;
        std::filesystem::create_directories(o_.outDir, ec);
        if (ec) return fail("cannot create " + o_.outDir + ": " + ec.message());

        countCases();
        const bool ok = (!o_.table1 || table1()) && (!o_.table2 || table2()) && (!o_.tableAdaptive || tableAdaptive()) &&
                        (!o_.tableNormals || tableNormals());
        if (lost_) {
            // No GL call may reach a reset context (the NVIDIA driver's epoxy lookups abort there):
            // its objects are abandoned, not deleted, and go with the process.
            (void)renderer_.release();
            (void)target_.release();
        } else glDeleteQueries(static_cast<GLsizei>(kQueryRing), queries_.data());
        // Partial results are written too (a reset or failure names its case above), but exit 1.
        return writeOutputs() && ok ? 0 : 1;
    }

private:
    int fail(const std::string& message) {
        log_ << "relevo bench: " << message << "\n";
        return 1;
    }
    bool failed(const std::string& message) {
        fail(message);
        return false;
    }
    std::vector<MapSpec> maps() const {
        std::vector<MapSpec> m(std::begin(kMaps), std::end(kMaps));
        if (o_.quick) m.resize(2);  // the two 128² maps
        return m;
    }
    std::vector<int> adaptiveInstanceCounts() const {
        if (o_.quick) return {1, 100};
        return {1, 100, 10000};
    }
    std::vector<SurfaceKind> normalsSurfaces() const {
        if (o_.quick) return {SurfaceKind::Sphere};
        return {std::begin(kSurfaces), std::end(kSurfaces)};
    }
    std::vector<int> instanceCounts() const {
        if (o_.quick) return {1, 10};
        return {std::begin(kInstanceCounts), std::end(kInstanceCounts)};
    }
    void countCases() {
        total_ = 0;
        if (o_.table1) total_ += static_cast<int>(maps().size()) * 3 * 2;
        if (o_.table2) total_ += 3 * 3 * static_cast<int>(instanceCounts().size());
        if (o_.tableAdaptive) total_ += 3 * 2 * static_cast<int>(adaptiveInstanceCounts().size());
        if (o_.tableNormals) total_ += 3 * static_cast<int>(normalsSurfaces().size()) * 2;
    }

    std::optional<Preset> loadPreset(const std::string& relative) {
        const std::string path = (std::filesystem::path(o_.presetsDir) / relative).string();
        PresetLoad load = loadPresetFile(path);
        if (!load.preset) {
            for (const Diagnostic& d : load.diagnostics) log_ << path << ": " << d.message << "\n";
            fail("cannot load preset " + path + " (use --presets DIR)");
            return std::nullopt;
        }
        return load.preset;
    }

    bool setGraph(const Graph& graph, const std::string& what) {
        Diagnostics diagnostics;
        graph_ = graph;
        if (renderer_->setGraph(graph, diagnostics)) return true;
        for (const Diagnostic& d : diagnostics) log_ << what << ": " << d.message << "\n";
        return failed("invalid graph for " + what);
    }

    // Distance at which the bounding sphere of the (possibly instanced, displaced) surface fills the view.
    double framedDistance(const RenderSettings& s, int instances, double fovY) const {
        const double relief = s.heightScale * std::max(std::abs(s.heightRange[0]), std::abs(s.heightRange[1]));
        const double extent = surfaceMaxExtent(s.surface, s.shape) + relief;
        const int k = instanceGridSide(instances);
        const double grid = std::sqrt(2.0) * 0.5 * double(k - 1) * s.instanceSpacing;
        return framingDistance(grid + extent, fovY, kFrameFraction);
    }

    // Tables 1 and 2 measure the thesis's method: one patch per surface at a uniform level.
    static RenderSettings thesisMode(RenderSettings s) {
        useTessMode(s, TessMode::Uniform);
        s.patches = {1, 1};
        s.normalSource = NormalSource::FiniteDifferences;  // the thesis's procedural normals
        return s;
    }
    // The adaptive table's mode, Relevo's default: the surface's default patch grid, adaptive levels,
    // Newton steps, analytic normals.
    static RenderSettings adaptiveMode(RenderSettings s) {
        useTessMode(s, TessMode::Adaptive);
        s.patches = {0, 0};
        s.normalSource = NormalSource::Analytic;
        return s;
    }

    bool table1() {
        for (const MapSpec& map : maps()) {
            auto preset = loadPreset(std::string("bench/") + map.name + ".json");
            if (!preset) return false;
            for (SurfaceKind surface : kSurfaces) {
                const std::string surfaceText(surfaceName(surface));
                RenderSettings s = thesisMode(renderSettingsFor(preset->graph.settings));
                s.surface = surface;
                if (!setGraph(preset->graph, map.name)) return false;
                Diagnostics diagnostics;
                auto baked = renderer_->bake(map.size, s, diagnostics);  // also becomes the POM textures
                if (!baked) {
                    for (const Diagnostic& d : diagnostics) log_ << map.name << ": " << d.message << "\n";
                    return failed(std::string("bake failed for ") + map.name);
                }
                // The tessellated variant reads the same baked map through an image_height node:
                // h = hmin + (hmax − hmin) · texel, as the thesis's precomputed-map method.
                const std::string imagePath = std::string("/relevo-bench/") + map.name + "/" + surfaceText;
                images_.put(imagePath, baked->heightPixels());
                Graph g;
                g.settings = preset->graph.settings;
                GraphBuilder b(g);
                const NodeId image = b.add("image_height");
                b.set(image, "path", ParamValue::makeString(imagePath));
                const NodeId scale = b.add("multiply"), offset = b.add("add");
                b.link(image, "out", scale, "a").link(b.constant(baked->hmax - baked->hmin), "out", scale, "b");
                b.link(scale, "out", offset, "a").link(b.constant(baked->hmin), "out", offset, "b");
                b.link(offset, "out", b.add("output"), "displacement");
                if (!setGraph(g, std::string(map.name) + " (baked)")) return false;

                s.heightRange = {baked->hmin, baked->hmax};
                s.tessInner = s.tessOuter = kTessLevel;
                s.pomTessLevel = kPomTessLevel;
                s.pomSoftShadows = false;
                s.pomHeightSource = PomHeightSource::BakedTexture;
                s.normalSource = NormalSource::NormalMap;
                s.instanceCount = 1;
                OrbitCamera camera;
                camera.distance = framedDistance(s, 1, camera.fovYDegrees);
                for (const char* variant : {"tess", "pom"}) {
                    CaseResult r;
                    r.table = 1;
                    r.name = map.name;
                    r.mapSize = map.size;
                    r.surface = surfaceText;
                    r.variant = variant;
                    r.tessLevel = r.variant == "tess" ? kTessLevel : kPomTessLevel;
                    if (!measure(r, r.variant == "tess" ? ProgramKind::Tessellated : ProgramKind::Pom, s, camera)) return false;
                }
            }
        }
        return true;
    }

    bool table2() {
        for (const char* material : kMaterials) {
            auto preset = loadPreset(std::string(material) + ".json");
            if (!preset) return false;
            if (!setGraph(preset->graph, material)) return false;
            for (SurfaceKind surface : kSurfaces) {
                RenderSettings s = thesisMode(renderSettingsFor(preset->graph.settings));
                s.surface = surface;
                // A small bake only to know the relief's height for the camera framing.
                Diagnostics diagnostics;
                auto baked = renderer_->bake(128, s, diagnostics);
                if (!baked) return failed(std::string("bake failed for ") + material);
                s.heightRange = {baked->hmin, baked->hmax};
                s.tessInner = s.tessOuter = kTessLevel;
                s.normalSource = NormalSource::FiniteDifferences;  // the thesis's procedural normals
                s.instanceSpacing = kInstanceSpacing;
                for (int n : instanceCounts()) {
                    s.instanceCount = n;
                    s.instancesPerDraw = o_.instancesPerDraw;
                    OrbitCamera camera;
                    camera.distance = framedDistance(s, n, camera.fovYDegrees);
                    CaseResult r;
                    r.table = 2;
                    r.name = material;
                    r.surface = std::string(surfaceName(surface));
                    r.variant = "tess";
                    r.tessLevel = kTessLevel;
                    r.instances = n;
                    r.drawsPerFrame = o_.instancesPerDraw > 0 ? (n + o_.instancesPerDraw - 1) / o_.instancesPerDraw : 1;
                    if (!measure(r, ProgramKind::Tessellated, s, camera)) return false;
                }
            }
        }
        return true;
    }

    // The thesis's uniform mode against adaptive tessellation: lumpy, marble, ridge on the sphere ×
    // instance counts × mode, framed as Table 2, with each case's image quality against a reference
    // of the same view at the densest tessellation and (single instances) its normals against the
    // CPU's true surface.
    bool tableAdaptive() {
        for (const char* material : kMaterials) {
            auto preset = loadPreset(std::string(material) + ".json");
            if (!preset || !setGraph(preset->graph, material)) return false;
            RenderSettings base = renderSettingsFor(preset->graph.settings);
            base.surface = SurfaceKind::Sphere;
            Diagnostics diagnostics;
            auto baked = renderer_->bake(128, thesisMode(base), diagnostics);
            if (!baked) return failed(std::string("bake failed for ") + material);
            base.heightRange = {baked->hmin, baked->hmax};
            base.instanceSpacing = kInstanceSpacing;
            for (int n : adaptiveInstanceCounts())
                for (const char* mode : {"uniform", "adaptive"}) {
                    RenderSettings s = std::string(mode) == "uniform" ? thesisMode(base) : adaptiveMode(base);
                    s.tessInner = s.tessOuter = kTessLevel;
                    s.instanceCount = n;
                    OrbitCamera camera;
                    camera.distance = framedDistance(s, n, camera.fovYDegrees);
                    CaseResult r;
                    r.table = kAdaptiveTable;
                    r.name = material;
                    r.surface = "sphere";
                    r.variant = "tess";
                    r.mode = mode;
                    r.tessLevel = s.tessMode == TessMode::Uniform ? kTessLevel : 0;
                    r.instances = n;
                    if (!measure(r, ProgramKind::Tessellated, s, camera)) return false;
                    if (!caseMatches(caseLabel(r), o_.match)) continue;
                    CaseResult& measured = results_.back();
                    measured.psnrDb = psnrDb(frame(ProgramKind::Tessellated, s, camera), frame(ProgramKind::Tessellated, reference(s), camera));
                    if (n == 1) measured.normalErrorMedianDeg = normalErrorMedian(ProgramKind::Tessellated, s, camera);
                }
        }
        return caseMatches("fidelity ridge plane", o_.match) ? fidelityViews() : true;
    }

    // Finite-difference (the thesis's) against analytic normals: lumpy, marble, ridge × sphere,
    // cylinder, torus, one instance at the thesis's uniform level 64, framed as Table 2; each case's
    // frame time and its normals' error against the CPU's exact normal where each pixel shaded.
    bool tableNormals() {
        for (const char* material : kMaterials) {
            auto preset = loadPreset(std::string(material) + ".json");
            if (!preset || !setGraph(preset->graph, material)) return false;
            for (SurfaceKind surface : normalsSurfaces()) {
                RenderSettings s = thesisMode(renderSettingsFor(preset->graph.settings));
                s.surface = surface;
                s.tessInner = s.tessOuter = kTessLevel;
                OrbitCamera camera;
                camera.distance = framedDistance(s, 1, camera.fovYDegrees);
                for (NormalSource normals : {NormalSource::FiniteDifferences, NormalSource::Analytic}) {
                    s.normalSource = normals;
                    CaseResult r;
                    r.table = kNormalsTable;
                    r.name = material;
                    r.surface = std::string(surfaceName(surface));
                    r.variant = "tess";
                    r.normals = normals == NormalSource::Analytic ? "analytic" : "differences";
                    if (!measure(r, ProgramKind::Tessellated, s, camera)) return false;
                    if (!caseMatches(caseLabel(r), o_.match)) continue;
                    const auto c = compareShadedNormals({*renderer_, *target_, graph_, &images_, o_.presetsDir},
                                                        ProgramKind::Tessellated, s, camera, 4);
                    if (!c || c->bothHit == 0) return failed("normals: cannot compare the " + caseLabel(r));
                    CaseResult& measured = results_.back();
                    measured.normalErrorMedianDeg = c->median;
                    measured.normalErrorP95Deg = c->p95;
                    measured.normalErrorMaxDeg = c->max;
                    log_ << "  normal error median " << c->median << "°, p95 " << c->p95 << "°, max " << c->max << "° over "
                         << c->bothHit << " pixels\n";
                }
            }
        }
        return true;
    }

    // The fidelity check: ridge on the plane head-on and at 30° elevation, the thesis's uniform
    // tessellation, adaptive tessellation and POM (1024² bake, as relevo render) against the true
    // surface; written to fidelity.csv.
    bool fidelityViews() {
        auto preset = loadPreset("ridge.json");
        if (!preset || !setGraph(preset->graph, "ridge")) return false;
        RenderSettings base = renderSettingsFor(preset->graph.settings);
        base.surface = SurfaceKind::Plane;
        Diagnostics diagnostics;
        auto baked = renderer_->bake(1024, thesisMode(base), diagnostics);
        if (!baked) return failed("bake failed for ridge on the plane");
        base.heightRange = {baked->hmin, baked->hmax};
        std::ostringstream csv;
        csv << "name,surface,elevation_deg,variant,mode,normal_error_median_deg,normal_error_p95_deg,pixels_compared\n";
        for (double elevation : {90.0, 30.0}) {
            OrbitCamera camera;
            camera.azimuthDegrees = 30.0;
            camera.elevationDegrees = elevation;
            camera.distance = framedDistance(base, 1, camera.fovYDegrees);
            struct Variant {
                const char* variant;
                const char* mode;
                ProgramKind kind;
                RenderSettings settings;
            };
            RenderSettings uniform = thesisMode(base);
            const RenderSettings adaptive = adaptiveMode(base);
            uniform.tessInner = uniform.tessOuter = kTessLevel;
            uniform.pomTessLevel = kPomTessLevel;
            for (const Variant& v : {Variant{"tess", "uniform", ProgramKind::Tessellated, uniform},
                                     Variant{"tess", "adaptive", ProgramKind::Tessellated, adaptive},
                                     Variant{"pom", "uniform", ProgramKind::Pom, uniform}}) {
                const auto c = normalComparison(v.kind, v.settings, camera, 12);
                if (!c) return failed("fidelity: cannot compare the " + std::string(v.variant) + " normals");
                csv << "ridge,plane," << elevation << ',' << v.variant << ',' << v.mode << ',' << c->median << ',' << c->p95 << ','
                    << c->bothHit << "\n";
                log_ << "fidelity ridge plane elevation " << elevation << " " << v.variant << " " << v.mode << ": median "
                     << c->median << "°, p95 " << c->p95 << "° over " << c->bothHit << " pixels\n";
            }
        }
        return write("fidelity.csv", csv.str());
    }

    // The densest tessellation of a view: adaptive at 1 pixel per edge, no detail cap.
    // The case's own per-pixel refinement is kept, so only the tessellation differs.
    static RenderSettings reference(const RenderSettings& c) {
        RenderSettings s = adaptiveMode(c);
        s.refineSteps = c.refineSteps;
        s.pixelsPerEdge = 1.0;
        s.detailCap = false;
        return s;
    }

    // The median angle between the shaded normals of a frame and the true surface's at about every
    // 12th pixel in each direction (the CPU reference ray-cast in double, core/fidelity.h).
    std::optional<double> normalErrorMedian(ProgramKind kind, RenderSettings s, const OrbitCamera& camera) {
        const auto comparison = normalComparison(kind, s, camera, 12);
        if (!comparison || comparison->bothHit == 0) return std::nullopt;
        return comparison->median;
    }

    std::optional<NormalComparison> normalComparison(ProgramKind kind, const RenderSettings& s, const OrbitCamera& camera, int stride) {
        return compareWithTrueSurface({*renderer_, *target_, graph_, &images_, o_.presetsDir}, kind, s, camera, stride);
    }

    // One lit frame's pixels.
    std::vector<std::uint8_t> frame(ProgramKind kind, const RenderSettings& s, const OrbitCamera& camera) {
        target_->clear(glm::vec4(0.09f, 0.09f, 0.11f, 1.0f), 1.0f);
        Diagnostics diagnostics;
        renderer_->draw(kind, s, camera, double(o_.width) / o_.height, diagnostics);
        return target_->readPixelsRGBA8();
    }

    bool drawFrame(ProgramKind kind, const RenderSettings& s, const OrbitCamera& camera, bool timed, std::size_t slot) {
        target_->clear(glm::vec4(0.09f, 0.09f, 0.11f, 1.0f), 1.0f);
        // The query begins after the clear, which is what opens llvmpipe's scene.
        if (timed) glBeginQuery(GL_TIME_ELAPSED, queries_[slot]);
        Diagnostics diagnostics;
        const bool ok = renderer_->draw(kind, s, camera, double(o_.width) / o_.height, diagnostics);
        // Submit the frame, as a swap would, before the query ends: llvmpipe bins at draw time and
        // rasterises only at a flush, so a query closed before it would miss the fragment work.
        glFlush();
        if (timed) glEndQuery(GL_TIME_ELAPSED);
        if (!ok)
            for (const Diagnostic& d : diagnostics) log_ << "draw: " << d.message << "\n";
        return ok;
    }

    bool measure(CaseResult& r, ProgramKind kind, const RenderSettings& s, const OrbitCamera& camera) {
        const std::string label = caseLabel(r);
        ++seen_;
        if (!caseMatches(label, o_.match)) return true;
        log_ << "[" << seen_ << "/" << total_ << "] " << label << " ..." << std::flush;
        r.cameraDistance = camera.distance;
        // Warm-up (at least one frame: compiles, uploads, and takes any first-draw timer garbage).
        using Clock = std::chrono::steady_clock;
        const auto warmStart = Clock::now();
        const auto over = [&](Clock::time_point since, double seconds) {
            return o_.caseSeconds > 0 && std::chrono::duration<double>(Clock::now() - since).count() > seconds;
        };
        FramePacer pacer;
        for (int i = 0; i < std::max(o_.warmupFrames, 1); ++i) {
            if (!drawFrame(kind, s, camera, false, 0)) return failed("draw failed");
            pacer.submitted();
            if (i == 0) glFinish();
            if (over(warmStart, o_.caseSeconds / 4)) break;  // slow cases: a few warm-up frames are enough
        }
        glFinish();

        std::vector<double> raw;
        raw.reserve(static_cast<std::size_t>(o_.frames));
        auto collect = [&](std::size_t slot) {
            GLuint64 ns = 0;
            glGetQueryObjectui64v(queries_[slot], GL_QUERY_RESULT, &ns);
            raw.push_back(static_cast<double>(ns) / 1e6);
        };
        const auto t0 = Clock::now();
        int frames = 0;
        for (; frames < o_.frames; ++frames) {
            if (frames >= 10 && over(t0, o_.caseSeconds)) break;
            const std::size_t slot = static_cast<std::size_t>(frames) % kQueryRing;
            // The slot was last used kQueryRing frames ago: its result is long since there.
            if (frames >= static_cast<int>(kQueryRing)) collect(slot);
            if (!drawFrame(kind, s, camera, true, slot)) return failed("draw failed");
            pacer.submitted();
        }
        glFinish();
        const auto t1 = Clock::now();
        const int first = std::max(0, frames - static_cast<int>(kQueryRing));
        for (int f = first; f < frames; ++f) collect(static_cast<std::size_t>(f) % kQueryRing);
        const double wallMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
        for (std::size_t i = 0; i < raw.size(); ++i) samples_ << label << "," << i << "," << raw[i] << "\n";

        std::vector<double> times;
        for (double ms : raw)
            if (plausible(ms, wallMs)) times.push_back(ms);
        r.frames = frames;
        r.rejectedSamples = static_cast<int>(raw.size() - times.size());
        if (times.empty()) {
            // Every sample was garbage: fall back to the wall clock per frame, and say so by the count.
            times.push_back(wallMs / frames);
        }
        r.gpuMsMedian = percentile(times, 50);
        r.gpuMsP5 = percentile(times, 5);
        r.gpuMsP95 = percentile(times, 95);
        r.wallFps = wallMs > 0 ? 1000.0 * frames / wallMs : 0.0;

        // One more frame under the pipeline statistics, then its depth buffer for the covered pixels.
        gl::PipelineStatistics stats;
        target_->clear(glm::vec4(0.09f, 0.09f, 0.11f, 1.0f), 1.0f);
        stats.begin();
        Diagnostics diagnostics;
        renderer_->draw(kind, s, camera, double(o_.width) / o_.height, diagnostics);
        stats.end();
        if (auto counts = stats.result()) {
            r.trianglesPerFrame = counts->primitivesGenerated;
            r.fragmentInvocations = counts->fragmentShaderInvocations;
        }
        std::vector<float> depth(static_cast<std::size_t>(o_.width) * o_.height);
        glGetTextureImage(target_->depthTexture(), 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                          static_cast<GLsizei>(depth.size() * sizeof(float)), depth.data());
        r.coveredPixels = static_cast<std::uint64_t>(std::count_if(depth.begin(), depth.end(), [](float d) { return d < 1.0f; }));
        r.thesisFps = thesisFps(r.table, r.name, r.surface, r.variant, r.instances);

        log_ << " " << r.gpuMsMedian << " ms median (" << r.fpsMedian() << " fps GPU, " << r.wallFps << " fps wall), "
             << r.trianglesPerFrame << " triangles";
        if (auto f = r.fragmentsPerCoveredPixel()) log_ << ", " << *f << " fragments/pixel";
        if (r.rejectedSamples) log_ << ", " << r.rejectedSamples << " timer samples rejected";
        log_ << "\n";
        results_.push_back(r);
        // A GPU reset makes every later number meaningless: stop, keeping what was measured before.
        if (context_->contextLost()) {
            lost_ = true;
            results_.pop_back();
            return failed("the GPU context was reset during " + label + " (its numbers are not kept; --instances-per-draw splits a frame's draw)");
        }
        if (const GLenum e = glGetError(); e != GL_NO_ERROR) return failed("GL error " + std::to_string(e) + " during " + label);
        return true;
    }

    bool write(const std::string& name, const std::string& contents) {
        const std::string path = (std::filesystem::path(o_.outDir) / name).string();
        if (Status written = writeFileAtomically(path, contents); !written) return failed(written.error().message);
        log_ << "wrote " << path << "\n";
        return true;
    }

    bool writeOutputs() {
        std::string csv = csvHeader();
        for (const CaseResult& r : results_) csv += csvRow(r, env_);
        if (!write("samples.csv", "case,frame,gpu_ms\n" + samples_.str())) return false;
        if (!write("results.csv", csv) || !write("results.md", markdownReport(results_, env_))) return false;
        for (auto [name, svg] : {std::pair{"figure18.svg", svgFigure18(results_)}, std::pair{"figure19.svg", svgFigure19(results_)},
                                 std::pair{"figure20.svg", svgFigure20(results_)}})
            if (!svg.empty() && !write(name, svg)) return false;
        return true;
    }

    const BenchOptions& o_;
    std::ostream& log_;
    BenchEnvironment env_;
    std::unique_ptr<gl::HeadlessContext> context_;
    std::unique_ptr<gl::RenderTarget> target_;
    MemoryImageLoader images_;
    std::unique_ptr<MaterialRenderer> renderer_;
    Graph graph_;  // the renderer's, for the CPU reference
    std::vector<GLuint> queries_;
    std::vector<CaseResult> results_;
    std::ostringstream samples_;  // every GL_TIME_ELAPSED sample, before the plausibility filter
    int seen_ = 0, total_ = 0;
    bool lost_ = false;
};

}  // namespace

int runBenchmark(const BenchOptions& options, std::ostream& log) {
    if (!options.merge.empty()) return runMerge(options, log);
    if (options.frames < 1) {
        log << "relevo bench: --frames must be at least 1\n";
        return 1;
    }
    Runner runner(options, log);
    return runner.run();
}

}  // namespace relevo::bench
