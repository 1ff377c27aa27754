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

}  // namespace relevo::bench
