// The lookup tables of the texture noise variants (shaders/lib/noise_lookup_texture_*.glsl) as GL
// textures. Programs declare them with layout(binding = ...) on reserved units, so no program sets a
// sampler uniform; whoever draws with such a program binds the tables first (MaterialRenderer does, in
// every context it draws in). Exported shader sets carry the texels for the host to upload.
#pragma once
#include <cstdint>
#include <vector>

#include "app/gl/objects.h"

namespace relevo {

// Reserved texture units, above every image-node unit (MaterialRenderer keeps image nodes below them).
// They must match the layout(binding = N) of the GLSL files named.
inline constexpr int kNoisePermutationUnit = 32;  // noise_lookup_texture_1d.glsl: isampler1D, GL_R32I
inline constexpr int kNoiseTableUnit = 33;        // noise_lookup_texture_2d.glsl: usampler2D, GL_RGBA8UI

// texture_2d's table: kNoiseTableWidth × kNoiseTableHeight RGBA8 texels, row 0 first.
//   rows 0..255, texel (X, Y): P[P[X] + Y], P[P[X] + Y + 1], P[P[X + 1] + Y], P[P[X + 1] + Y + 1]
//   row 256, texel i:          P[i], P[i + 1], 0, 0
// (P = Perlin's permutation, every index & 255).
inline constexpr int kNoiseTableWidth = 256, kNoiseTableHeight = 257;
std::vector<std::uint8_t> noiseTableTexels();

class NoiseTables {
public:
    // Needs a current context; the textures belong to its share group.
    static NoiseTables create();
    // Binds both tables on their reserved units of the current context (cheap; unit bindings are
    // per context and anyone may have rebound them since).
    void bind() const;

private:
    gl::Texture permutation_;  // 256 texels GL_R32I, GL_TEXTURE_1D
    gl::Texture table_;        // GL_RGBA8UI, GL_TEXTURE_2D
};

}  // namespace relevo
