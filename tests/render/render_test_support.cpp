// Shared pieces of the renderer tests.
#include "render_test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <random>
#include <set>

#include "app/gl/render_target.h"
#include "app/image/oiio_image_loader.h"
#include "tests/support/list_params.h"
#include "core/eval.h"
#include "core/graph_builder.h"
#include "core/preset.h"
#include "tests/support/process.h"

namespace relevo::render_test {

std::filesystem::path sourceDir() { return RELEVO_SOURCE_DIR; }
std::filesystem::path testDir() { return RELEVO_RENDER_TEST_DIR; }

std::vector<std::filesystem::path> shippedPresets() {
    std::vector<std::filesystem::path> out;
    for (const auto& entry : std::filesystem::directory_iterator(sourceDir() / "materials"))
        if (entry.is_regular_file() && entry.path().extension() == ".json") out.push_back(entry.path());
    std::sort(out.begin(), out.end());
    return out;
}

Graph loadPresetGraph(const std::filesystem::path& path) {
    PresetLoad load = loadPresetFile(path.string());
    if (!load.preset) {
        std::string text;
        for (const Diagnostic& d : load.diagnostics) text += formatDiagnostic(d) + "\n";
        ADD_FAILURE() << "cannot load " << path << ":\n" << text;
        return {};
    }
    return load.preset->graph;
}

// [SECTION] Images
void FakeImageLoader::add(const std::string& path, ImagePixels pixels) {
    images_[path] = std::make_shared<const ImageSampler>(std::move(pixels));
}

Result<std::shared_ptr<const ImageSampler>> FakeImageLoader::load(const std::string& path) {
    auto it = images_.find(path);
    if (it == images_.end()) return Diagnostic::error(ErrorCode::Image, "cannot read image '" + path + "': no such file");
    return it->second;
}

ImagePixels testImage(int width, int height, int channels, int seed) {
    ImagePixels p{width, height, channels, {}};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c)
                p.data.push_back(static_cast<float>(0.5 + 0.5 * std::sin(1.3 * x + 2.1 * y + 0.37 * x * y + 0.9 * c + seed)));
    return p;
}

void addFakeImages(FakeImageLoader& loader) {
    loader.add(resolvePath(kFakeBaseDir, kFakeImage), testImage(7, 5, 3, 1));
}

// [SECTION] Graphs for every node type
namespace {

void setParams(GraphBuilder& b, const std::string& type, NodeId id) {
    auto f = [&](const char* name, double v) { b.set(id, name, ParamValue::makeFloat(v)); };
    if (type == "noise") {
        f("frequency", 1.7);
        f("amplitude", 0.8);
        b.set(id, "offset", ParamValue::makeVec3(0.3, -1.2, 0.5));
    } else if (type == "fbm" || type == "turbulence") {
        f("frequency", 1.3);
        f("amplitude", 0.7);
        b.set(id, "octaves", ParamValue::makeInt(5));
    } else if (type == "stripes") {
        f("frequency", 1.6);
    } else if (type == "clamp") {
        f("min", -0.5);
        f("max", 0.8);
    } else if (type == "pow") {
        f("exponent", 1.5);
    } else if (type == "remap") {
        f("inMin", -1.0);
        f("inMax", 3.0);
        f("outMin", 0.5);
        f("outMax", -2.0);
    } else if (type == "constant") {
        f("value", 0.37);
    } else if (type == "constant_vec3") {
        b.set(id, "value", ParamValue::makeVec3(0.1, -0.2, 0.3));
    } else if (type == "color") {
        b.set(id, "value", ParamValue::makeColor(0.2, 0.4, 0.6));
    } else if (type == "parameter") {
        f("value", 0.42);
    } else if (type == "transform") {
        b.set(id, "scale", ParamValue::makeVec3(2.0, -1.0, 0.5));
        b.set(id, "translate", ParamValue::makeVec3(0.1, 0.2, -0.3));
    } else if (type == "smoothstep") {
        f("edge0", -0.5);
        f("edge1", 1.5);
    } else if (type == "step") {
        f("edge", 0.3);
    } else if (type == "modulo") {
        f("divisor", 0.7);
    } else if (type == "terrace") {
        b.set(id, "steps", ParamValue::makeInt(3));
        f("smoothness", 0.6);
    } else if (type == "map_range") {
        f("from_min", -1.0);
        f("from_max", 2.0);
        f("to_min", 0.5);
        f("to_max", -1.0);
        b.set(id, "interpolation_type", ParamValue::makeEnum(2));
    } else if (type == "vector_rotate") {
        b.set(id, "axis", ParamValue::makeVec3(1.0, 2.0, -0.5));
    } else if (type == "wave") {
        b.set(id, "wave_type", ParamValue::makeEnum(1));
        b.set(id, "wave_profile", ParamValue::makeEnum(2));
        f("scale", 0.5);
        f("phase_offset", 0.4);
    } else if (type == "gradient_texture") {
        b.set(id, "gradient_type", ParamValue::makeEnum(2));
    } else if (type == "mix_color") {
        b.set(id, "blend_type", ParamValue::makeEnum(9));
    } else if (type == "hsv") {
        f("hue", 0.3);
        f("saturation", 1.5);
        f("value", 0.8);
    } else if (type == "image_height") {
        b.set(id, "path", ParamValue::makeString(kFakeImage));
        b.set(id, "tiling", ParamValue::makeVec2(2.0, 3.0));
        b.set(id, "channel", ParamValue::makeEnum(1));
    }
}

// Inputs with a constant fallback that are linked to something varying (the others keep their
// fallbacks), so that the node's output moves.
const std::set<std::pair<std::string, std::string>> linkedConstantInputs = {
    {"mix_color", "fac"}, {"mix_color", "a"}, {"hsv", "color"}, {"vector_scale", "scale"}, {"vector_rotate", "angle"}};

}  // namespace

NodeTypeGraph graphForNodeType(const NodeDef& def) {
    NodeTypeGraph result;
    Graph& g = result.graph;
    GraphBuilder b(g);
    if (def.type == kOutputNodeType) {
        const NodeId out = b.add(def.type);
        b.link(b.constant(0.05), "out", out, "displacement");
        const NodeId color = b.add("color");
        b.link(color, "out", out, "base_color");
        result.subjects.push_back(out);
        return result;
    }
    const NodeId position = b.add("position");
    const NodeId uv = b.add("uv");
    const NodeId split = b.add("split");
    b.link(position, "out", split, "v");
    std::vector<PinRef> floats, vec2s, vec3s;

    const bool generic = std::any_of(def.inputs.begin(), def.inputs.end(), [](const PinDef& p) { return p.type == PinType::Generic; });
    const std::vector<PinType> variants = generic ? std::vector<PinType>{PinType::Float, PinType::Vec2, PinType::Vec3}
                                                  : std::vector<PinType>{PinType::Float};
    for (PinType variant : variants) {
        const NodeId id = b.add(def.type);
        setParams(b, def.type, id);
        result.subjects.push_back(id);
        for (std::size_t i = 0; i < def.inputs.size(); ++i) {
            const PinDef& pin = def.inputs[i];
            if (pin.type == PinType::Generic) {
                // The first input sets the type and varies over the points; the others are constants
                // (float constants splat into vec2 and vec3), away from zero so divide stays finite.
                if (i == 0) {
                    if (variant == PinType::Float) b.link(split, "x", id, pin.name);
                    else if (variant == PinType::Vec2) b.link(uv, "out", id, pin.name);
                    else b.link(position, "out", id, pin.name);
                } else if (variant == PinType::Vec3) {
                    const NodeId c = b.add("constant_vec3");
                    b.set(c, "value", i == 1 ? ParamValue::makeVec3(1.3, -0.7, 2.1) : ParamValue::makeVec3(0.25, 0.5, 0.75));
                    b.link(c, "out", id, pin.name);
                } else {
                    b.link(b.constant(i == 1 ? 1.7 : 0.3), "out", id, pin.name);
                }
            } else if (def.type == "combine") {
                if (pin.name == "x") b.link(split, "y", id, pin.name);
                else if (pin.name == "z") b.link(b.constant(0.25), "out", id, pin.name);
                // y stays unlinked: its constant fallback.
            } else if (linkedConstantInputs.count({def.type, pin.name})) {
                if (pin.type == PinType::Float) b.link(split, "y", id, pin.name);
                else b.link(position, "out", id, pin.name);
            } else if (pin.fallback == InputDefault::Required && pin.type == PinType::Vec3 && i > 0 &&
                       def.inputs[i - 1].type == PinType::Vec3) {
                // A second vector (dot, cross, distance): a moved and stretched position, not the same one.
                const NodeId moved = b.add("transform");
                b.set(moved, "scale", ParamValue::makeVec3(0.5, -1.5, 2.0)).set(moved, "translate", ParamValue::makeVec3(0.3, 0.1, -0.2));
                b.link(position, "out", moved, "p").link(moved, "out", id, pin.name);
            } else if (pin.fallback == InputDefault::Required) {
                if (pin.type == PinType::Float) b.link(split, "x", id, pin.name);
                else if (pin.type == PinType::Vec2) b.link(uv, "out", id, pin.name);
                else b.link(position, "out", id, pin.name);
            }
            // Other inputs with fallbacks (position, uv) stay unlinked, so the fallbacks are covered.
        }
        for (const PinDef& out : def.outputs) {
            const PinType type = out.type == PinType::Generic ? variant : out.type;
            (type == PinType::Float ? floats : type == PinType::Vec2 ? vec2s : vec3s).push_back({id, out.name});
        }
    }

    const NodeId output = b.add(std::string(kOutputNodeType));
    for (const PinRef& v : vec2s) {
        const NodeId image = b.add("image_height");
        b.set(image, "path", ParamValue::makeString(kFakeImage));
        b.link(v.node, v.pin, image, "uv");
        floats.push_back({image, "out"});
    }
    for (const PinRef& v : vec3s) {
        const NodeId s = b.add("split");
        b.link(v.node, v.pin, s, "v");
        floats.push_back({s, "z"});
    }
    if (!vec3s.empty()) b.link(vec3s.front().node, vec3s.front().pin, output, "base_color");
    PinRef sum = floats.empty() ? PinRef{b.constant(0.0), "out"} : floats.front();
    for (std::size_t i = 1; i < floats.size(); ++i) {
        const NodeId add = b.add("add");
        b.link(sum.node, sum.pin, add, "a").link(floats[i].node, floats[i].pin, add, "b");
        sum = {add, "out"};
    }
    const NodeId scale = b.add("multiply");
    b.link(sum.node, sum.pin, scale, "a").link(b.constant(0.05), "out", scale, "b");
    b.link(scale, "out", output, "displacement");
    return result;
}

void randomiseParams(Graph& graph, NodeId id, std::mt19937& rng) {
    Node& node = *graph.findNode(id);
    const NodeDef& def = *findNodeDef(node.type);
    if (node.type == "parameter") return;  // its value must stay within its own min and max
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    for (const ParamDef& p : def.params) {
        double lo = std::max(p.min, -3.0), hi = std::min(p.max, 3.0);
        if (p.name == "frequency") lo = 0.2, hi = 3.0;
        if (p.name == "lacunarity") lo = 1.0, hi = 2.3;
        if (p.name == "exponent") lo = 1.0, hi = 4.0;  // below 1 the slope is unbounded near 0
        if (p.type == ParamType::Float) node.params[p.name] = ParamValue::makeFloat(uniform(lo, hi));
        if (p.type == ParamType::Int && p.name == "octaves")
            node.params[p.name] = ParamValue::makeInt(std::uniform_int_distribution<int>(1, 6)(rng));
        if (p.type == ParamType::Vec3) node.params[p.name] = ParamValue::makeVec3(uniform(lo, hi), uniform(lo, hi), uniform(lo, hi));
        if (p.type == ParamType::Vec2) node.params[p.name] = ParamValue::makeVec2(uniform(lo, hi), uniform(lo, hi));
    }
    test::orderListParams(graph, id);
    if (node.type == "remap") node.params["inMax"] = ParamValue::makeFloat(node.params["inMin"].number[0] + uniform(0.5, 3.0));
    for (const char* edges : {"smoothstep", "map_range"}) {
        if (node.type != edges) continue;
        const std::string lo = node.type == "smoothstep" ? "edge0" : "from_min", hi = node.type == "smoothstep" ? "edge1" : "from_max";
        node.params[hi] = ParamValue::makeFloat(node.params[lo].number[0] + uniform(0.5, 3.0));  // not too steep for floats
    }
    if (node.type == "modulo") node.params["divisor"] = ParamValue::makeFloat(uniform(0.5, 3.0));
    if (node.type == "clamp") node.params["max"] = ParamValue::makeFloat(node.params["min"].number[0] + uniform(0.2, 2.0));
}

std::vector<SurfacePoint> randomPoints(int count, double maxRadius, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0), uvDist(-1.5, 2.5);
    auto round = [](double v) { return double(static_cast<float>(v)); };
    std::vector<SurfacePoint> points;
    while (static_cast<int>(points.size()) < count) {
        std::array<double, 3> p{unit(rng), unit(rng), unit(rng)}, n{unit(rng), unit(rng), unit(rng)};
        const double lp = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        const double ln = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (lp > 1.0 || ln < 0.1) continue;
        SurfacePoint s;
        for (int c = 0; c < 3; ++c) {
            s.position[c] = round(p[c] * maxRadius);
            s.normal[c] = round(n[c] / ln);
        }
        s.uv = {round(uvDist(rng)), round(uvDist(rng))};
        points.push_back(s);
    }
    return points;
}

// [SECTION] Drawing and comparing
Image drawVariant(MaterialRenderer& renderer, ProgramKind variant, const RenderSettings& settings, const OrbitCamera& camera,
                  int width, int height, const std::array<float, 4>& clearColor) {
    auto target = gl::RenderTarget::create({width, height, {gl::ColorFormat::RGBA8}, gl::DepthFormat::Depth24});
    if (!target) {
        ADD_FAILURE() << "no render target: " << target.error().message;
        return {};
    }
    target->bind();
    target->clear(glm::vec4(clearColor[0], clearColor[1], clearColor[2], clearColor[3]));
    Diagnostics diagnostics;
    if (!renderer.draw(variant, settings, camera, double(width) / height, diagnostics)) {
        std::string text;
        for (const Diagnostic& d : diagnostics) text += formatDiagnostic(d) + "\n";
        ADD_FAILURE() << "draw of " << programName(variant) << " failed:\n" << text;
        return {};
    }
    Image image{width, height, target->readPixelsRGBA8()};
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return image;
}

std::vector<bool> coverageMask(const Image& image) {
    std::vector<bool> mask(static_cast<std::size_t>(image.width) * image.height);
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = image.rgba[4 * i + 3] > 0;
    return mask;
}

int countDifferent(const std::vector<bool>& a, const std::vector<bool>& b) {
    if (a.size() != b.size()) return -1;
    int n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
    return n;
}

ImageDifference compareImages(const Image& a, const Image& b, int threshold, const std::vector<bool>* mask) {
    ImageDifference d;
    if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size()) {
        d.meanAbs = d.fractionOver = 1e9;
        return d;
    }
    double sum = 0.0;
    int over = 0;
    for (std::size_t i = 0; i < a.rgba.size() / 4; ++i) {
        if (mask && !(*mask)[i]) continue;
        int worst = 0;
        for (std::size_t c = 0; c < 3; ++c) {
            const int diff = std::abs(int(a.rgba[4 * i + c]) - int(b.rgba[4 * i + c]));
            sum += diff;
            worst = std::max(worst, diff);
        }
        over += worst > threshold;
        ++d.compared;
    }
    if (d.compared > 0) {
        d.meanAbs = sum / (3.0 * d.compared);
        d.fractionOver = double(over) / d.compared;
    }
    return d;
}

bool writePng(const std::filesystem::path& path, const Image& image, std::string& error) {
    ImagePixels pixels{image.width, image.height, 4, {}};
    pixels.data.reserve(image.rgba.size());
    for (std::uint8_t v : image.rgba) pixels.data.push_back(v / 255.0f);
    Status written = writeImage(path.string(), pixels, 8);
    if (!written) error = written.error().message;
    return written.ok();
}

std::optional<Image> readPng(const std::filesystem::path& path, std::string& error) {
    OiioImageLoader loader;
    auto sampler = loader.load(path.string());
    if (!sampler) {
        error = sampler.error().message;
        return std::nullopt;
    }
    const ImagePixels& p = (*sampler)->pixels();
    Image image{p.width, p.height, std::vector<std::uint8_t>(static_cast<std::size_t>(p.width) * p.height * 4, 255)};
    for (std::size_t i = 0; i < static_cast<std::size_t>(p.width) * p.height; ++i)
        for (int c = 0; c < std::min(p.channels, 4); ++c)
            image.rgba[4 * i + c] =
                static_cast<std::uint8_t>(std::lround(std::clamp(p.data[i * p.channels + c], 0.0f, 1.0f) * 255.0f));
    return image;
}

std::filesystem::path freshTempDir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("relevo_render_tests_" + std::to_string(::getpid())) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

int runCommand(const std::string& command, std::string& output) {
    relevo::test::CommandResult r = relevo::test::runShell(command);
    output = std::move(r.out);
    return r.exitCode;
}

std::string shellQuote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

OrbitCamera cameraAt(double azimuth, double elevation, double distance) {
    OrbitCamera c;
    c.azimuthDegrees = azimuth;
    c.elevationDegrees = elevation;
    c.distance = distance;
    return c;
}

int enclosedBackgroundPixels(const Image& image) {
    const std::vector<bool> covered = coverageMask(image);
    const int w = image.width, h = image.height;
    std::vector<bool> reached(covered.size(), false);
    std::deque<int> queue;
    auto visit = [&](int x, int y) {
        const int i = y * w + x;
        if (x < 0 || y < 0 || x >= w || y >= h || covered[static_cast<std::size_t>(i)] || reached[static_cast<std::size_t>(i)]) return;
        reached[static_cast<std::size_t>(i)] = true;
        queue.push_back(i);
    };
    for (int x = 0; x < w; ++x) visit(x, 0), visit(x, h - 1);
    for (int y = 0; y < h; ++y) visit(0, y), visit(w - 1, y);
    while (!queue.empty()) {
        const int i = queue.front();
        queue.pop_front();
        visit(i % w + 1, i / w), visit(i % w - 1, i / w), visit(i % w, i / w + 1), visit(i % w, i / w - 1);
    }
    int enclosed = 0;
    for (std::size_t i = 0; i < covered.size(); ++i) enclosed += !covered[i] && !reached[i];
    return enclosed;
}

}  // namespace relevo::render_test
