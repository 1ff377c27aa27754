// Node 'image_height': a channel of an image, GL_LINEAR + GL_REPEAT (the renderer sets the sampler state)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
void node_image_height(vec2 uv, vec2 tiling, int channel, sampler2D image, out float out_) {
    out_ = texture(image, uv * tiling)[clamp(channel, 0, 3)];
}

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
// The derivative of the bilinear filter GL_LINEAR applies: in texel space s = uv·tiling·size − ½ the
// value blends the four texels around floor(s); its slope is taken inside that cell (it jumps at
// texel edges). The fetched texels are those GL_REPEAT blends.
void node_image_height_jet(mat3x2 uv, vec2 tiling, int channel, sampler2D image, out vec3 out_) {
    int c = clamp(channel, 0, 3);
    ivec2 size = textureSize(image, 0);
    vec2 s = uv[0] * tiling * vec2(size) - 0.5;
    vec2 cell = floor(s), f = s - cell;
    ivec2 i0 = clamp(ivec2(cell - vec2(size) * floor(cell / vec2(size))), ivec2(0), size - 1);
    ivec2 i1 = (i0 + 1) % size;
    float t00 = texelFetch(image, i0, 0)[c], t10 = texelFetch(image, ivec2(i1.x, i0.y), 0)[c];
    float t01 = texelFetch(image, ivec2(i0.x, i1.y), 0)[c], t11 = texelFetch(image, i1, 0)[c];
    vec2 slope = vec2(mix(t10 - t00, t11 - t01, f.y), mix(t01 - t00, t11 - t10, f.x)) * tiling * vec2(size);
    out_ = vec3(texture(image, uv[0] * tiling)[c], dot(slope, uv[1]), dot(slope, uv[2]));
}
