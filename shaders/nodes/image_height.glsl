// Node 'image_height': a channel of an image, GL_LINEAR + GL_REPEAT (the renderer sets the sampler state)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_image_height(vec2 uv, vec2 tiling, int channel, sampler2D image, out float result) {
    result = texture(image, uv * tiling)[clamp(channel, 0, 3)];
}
