// How close a frame is to a reference: PSNR over RGB, and the shaded normals against the CPU's
// ray-cast true surface (core/fidelity.h), for the adaptive table's quality columns.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/gl/render_target.h"
#include "app/render/camera.h"
#include "app/render/material_renderer.h"
#include "core/fidelity.h"

namespace relevo::bench {

// Peak signal-to-noise ratio of two RGBA8 images of one size over their RGB channels, in dB;
// kIdenticalPsnrDb when they are equal (the CSV holds only finite numbers).
inline constexpr double kIdenticalPsnrDb = 100.0;
double psnrDb(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

// What draws the frame (a target bound as the framebuffer, its size the viewport's) and the graph it
// draws, for the CPU reference (images relative to baseDir).
struct FidelityScene {
    MaterialRenderer& renderer;
    gl::RenderTarget& target;
    const Graph& graph;
    ImageLoader* images;
    std::string baseDir;
};

// Draws the variant with object-space normals as colours (one instance at the origin) and compares
// them with the true surface's at every stride-th pixel in both directions; nullopt when it cannot draw.
std::optional<NormalComparison> compareWithTrueSurface(const FidelityScene& scene, ProgramKind kind, RenderSettings settings,
                                                       const OrbitCamera& camera, int stride);

// The normals a variant shades against the CPU's exact normal (core/ray_cast.h DisplacedSurface::normal)
// at the very surface point each pixel shaded — its uv read back from a second pass (Shading::SurfaceUv)
// — in float targets: the error of the normal computation alone, free of 8-bit quantisation and of
// where the rays hit. Every stride-th pixel in both directions; nullopt when it cannot draw.
std::optional<NormalComparison> compareShadedNormals(const FidelityScene& scene, ProgramKind kind, RenderSettings settings,
                                                     const OrbitCamera& camera, int stride);

}  // namespace relevo::bench
