// PSNR of two frames; rendered normals against the true surface.
#include "app/bench/image_fidelity.h"

#include <algorithm>
#include <cmath>

#include "core/eval.h"

namespace relevo::bench {

double psnrDb(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    const std::size_t n = std::min(a.size(), b.size()) / 4 * 4;
    double squared = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (i % 4 == 3) continue;  // alpha
        const double d = double(a[i]) - double(b[i]);
        squared += d * d;
        ++count;
    }
    if (count == 0 || squared == 0.0) return kIdenticalPsnrDb;
    const double mse = squared / double(count);
    return std::min(10.0 * std::log10(255.0 * 255.0 / mse), kIdenticalPsnrDb);
}

std::optional<NormalComparison> compareWithTrueSurface(const FidelityScene& scene, ProgramKind kind, RenderSettings s,
                                                       const OrbitCamera& camera, int stride) {
    const int width = scene.target.width(), height = scene.target.height();
    s.shading = Shading::Normals;
    scene.target.clear(glm::vec4(0.0f), 1.0f);  // alpha 0: background (the normals shader writes 1)
    Diagnostics diagnostics;
    const double aspect = double(width) / height;
    if (!scene.renderer.draw(kind, s, camera, aspect, diagnostics)) return std::nullopt;
    const std::vector<std::uint8_t> rgba = scene.target.readPixelsRGBA8();
    auto evaluator = Evaluator::create(scene.graph, diagnostics, scene.images, scene.baseDir);
    if (!evaluator) return std::nullopt;
    const DisplacementBounds& b = scene.renderer.displacementBounds(s.surface, s.shape);
    const DisplacedSurface surface(*evaluator, s.surface, s.shape, s.heightScale, b.height, b.maxFrequency, b.rate);
    if (!surface.usable()) return std::nullopt;
    const std::vector<std::array<int, 2>> pixels = selectPixels(width, height, PixelSubset{stride, 0, 1});
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(camera.viewProjection(aspect)));
    const auto reference = castFidelitySamples(surface, inverse, width, height, pixels, {}, 0);
    const auto rendered = readRenderedNormals(NormalImage{rgba, width, height, 4, false, {0, 0, 0, 0}}, pixels);
    return compareNormals(reference, rendered);
}

std::optional<NormalComparison> compareShadedNormals(const FidelityScene& scene, ProgramKind kind, RenderSettings s,
                                                     const OrbitCamera& camera, int stride) {
    const int width = scene.target.width(), height = scene.target.height();
    auto target = gl::RenderTarget::create({width, height, {gl::ColorFormat::RGBA32F}, gl::DepthFormat::Depth24});
    if (!target) return std::nullopt;
    target->bind();
    auto pass = [&](Shading shading) -> std::optional<std::vector<float>> {
        s.shading = shading;
        target->clear(glm::vec4(0.0f), 1.0f);  // alpha 0: background
        Diagnostics diagnostics;
        if (!scene.renderer.draw(kind, s, camera, double(width) / height, diagnostics)) return std::nullopt;
        return target->readPixelsFloat();
    };
    const auto normals = pass(Shading::Normals), uvs = pass(Shading::SurfaceUv);
    scene.target.bind();
    if (!normals || !uvs) return std::nullopt;
    Diagnostics diagnostics;
    auto evaluator = Evaluator::create(scene.graph, diagnostics, scene.images, scene.baseDir);
    if (!evaluator) return std::nullopt;
    const DisplacementBounds& b = scene.renderer.displacementBounds(s.surface, s.shape);
    const DisplacedSurface surface(*evaluator, s.surface, s.shape, s.heightScale, b.height, b.maxFrequency, b.rate);
    if (!surface.usable()) return std::nullopt;
    std::vector<FidelitySample> exact, shaded;
    for (int y = stride / 2; y < height; y += stride)
        for (int x = stride / 2; x < width; x += stride) {
            const std::size_t i = 4 * (static_cast<std::size_t>(y) * width + x);
            FidelitySample e, g;
            e.x = g.x = x;
            e.y = g.y = y;
            e.hit = g.hit = (*normals)[i + 3] == 1.0f;
            if (e.hit) {
                for (std::size_t k = 0; k < 3; ++k) g.normal[k] = 2.0 * (*normals)[i + k] - 1.0;
                e.normal = surface.normal((*uvs)[i], (*uvs)[i + 1]);
            }
            exact.push_back(e);
            shaded.push_back(g);
        }
    return compareNormals(exact, shaded);
}

}  // namespace relevo::bench
