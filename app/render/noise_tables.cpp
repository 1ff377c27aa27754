// Perlin's permutation and the GPU Gems 2 corner table as integer textures (exact: no filtering).
#include "app/render/noise_tables.h"

#include "core/perlin.h"

namespace relevo {
namespace {

int perm(int i) { return perlinPermutation()[static_cast<std::size_t>(i & 255)]; }

gl::Texture integerTexture(GLenum target) {
    gl::Texture t = gl::Texture::create(target);
    // Integer textures are only complete with nearest filtering; texelFetch ignores it anyway.
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(t.id(), GL_TEXTURE_MAX_LEVEL, 0);
    return t;
}

}  // namespace

std::vector<std::uint8_t> noiseTableTexels() {
    std::vector<std::uint8_t> texels(static_cast<std::size_t>(kNoiseTableWidth) * kNoiseTableHeight * 4, 0);
    auto at = [&](int x, int y) { return texels.begin() + (static_cast<std::ptrdiff_t>(y) * kNoiseTableWidth + x) * 4; };
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) {
            const int a = perm(x) + y, b = perm(x + 1) + y;
            auto t = at(x, y);
            t[0] = static_cast<std::uint8_t>(perm(a));
            t[1] = static_cast<std::uint8_t>(perm(a + 1));
            t[2] = static_cast<std::uint8_t>(perm(b));
            t[3] = static_cast<std::uint8_t>(perm(b + 1));
        }
    for (int i = 0; i < 256; ++i) {
        auto t = at(i, 256);
        t[0] = static_cast<std::uint8_t>(perm(i));
        t[1] = static_cast<std::uint8_t>(perm(i + 1));
    }
    return texels;
}

NoiseTables NoiseTables::create() {
    NoiseTables n;
    n.permutation_ = integerTexture(GL_TEXTURE_1D);
    glTextureStorage1D(n.permutation_.id(), 1, GL_R32I, 256);
    glTextureSubImage1D(n.permutation_.id(), 0, 0, 256, GL_RED_INTEGER, GL_INT, perlinPermutation().data());
    n.table_ = integerTexture(GL_TEXTURE_2D);
    glTextureStorage2D(n.table_.id(), 1, GL_RGBA8UI, kNoiseTableWidth, kNoiseTableHeight);
    const std::vector<std::uint8_t> texels = noiseTableTexels();
    glTextureSubImage2D(n.table_.id(), 0, 0, 0, kNoiseTableWidth, kNoiseTableHeight, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, texels.data());
    return n;
}

void NoiseTables::bind() const {
    glBindTextureUnit(kNoisePermutationUnit, permutation_.id());
    glBindTextureUnit(kNoiseTableUnit, table_.id());
}

}  // namespace relevo
