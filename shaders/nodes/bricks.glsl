// Node 'bricks': Blender's Brick Texture over uv · scale, fac 1 on a brick and 0 in the mortar with a
// smoothstep bevel (C++ twin: core/nodes/pattern_nodes.cpp, brickFac).
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
// Written once on float jets (lib/alu.glsl); the value functions run them with zero derivatives.
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
vec3 relevo_bricksFac(vec3 u, vec3 v, float scale, float mortarSize, float mortarSmooth, float width, float height,
                      float offset, int offsetFrequency, out float tint) {
    vec3 px = u * scale, py = v * scale;
    float row = relevo_cellOf(py.x / height);
    float frequency = float(offsetFrequency);
    bool shifted = offsetFrequency > 0 && row - frequency * floor(row / frequency) == 0.0;
    float shift = shifted ? width * offset : 0.0;
    float brick = relevo_cellOf((px.x + shift) / width);
    tint = relevo_cellHash(brick, row);
    vec3 x = (px + vec3(shift, 0.0, 0.0)) - vec3(width * brick, 0.0, 0.0);
    vec3 y = py - vec3(height * row, 0.0, 0.0);
    vec3 d = relevo_jetMin(relevo_jetMin(x, y), relevo_jetMin(vec3(width, 0.0, 0.0) - x, vec3(height, 0.0, 0.0) - y));
    if (mortarSize + mortarSmooth > mortarSize) return relevo_smoothstepOfJet(mortarSize, mortarSize + mortarSmooth, d);
    return vec3(d.x < mortarSize ? 0.0 : 1.0, 0.0, 0.0);
}
void node_bricks_jet(mat3x2 uv, float scale, float mortar_size, float mortar_smooth, float brick_width, float row_height,
                     float offset, int offset_frequency, vec3 color1, vec3 color2, vec3 mortar, out mat3 color, out vec3 fac) {
    float tint;
    fac = relevo_bricksFac(relevo_jetAt(uv, 0), relevo_jetAt(uv, 1), scale, mortar_size, mortar_smooth, brick_width, row_height,
                           offset, offset_frequency, tint);
    vec3 brick = color1 * (1.0 - tint) + color2 * tint;
    color = mat3(mortar * (1.0 - fac.x) + brick * fac.x, (brick - mortar) * fac.y, (brick - mortar) * fac.z);
}
void node_bricks(vec2 uv, float scale, float mortar_size, float mortar_smooth, float brick_width, float row_height, float offset,
                 int offset_frequency, vec3 color1, vec3 color2, vec3 mortar, out vec3 color, out float fac) {
    mat3 c;
    vec3 f;
    node_bricks_jet(relevo_jetConstant(uv), scale, mortar_size, mortar_smooth, brick_width, row_height, offset, offset_frequency,
                    color1, color2, mortar, c, f);
    color = c[0];
    fac = f.x;
}
