// Node 'hex_tiles': pointy-top hexagonal tiles over uv · scale (C++ twin: core/nodes/pattern_nodes.cpp,
// hexEdgeDistance): fac, the distance to the tile's edge, a random id per tile.
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
// Written once on float jets (lib/alu.glsl); the value functions run them with zero derivatives.
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
vec3 relevo_hexDistance(vec3 u, vec3 v, float scale, out float id) {
    vec3 px = u * scale, py = v * scale;
    float ai = relevo_cellOf(px.x), aj = relevo_cellOf(py.x / RELEVO_ALU_SQRT3);
    float bi = relevo_cellOf(px.x - 0.5), bj = relevo_cellOf((py.x - 0.5 * RELEVO_ALU_SQRT3) / RELEVO_ALU_SQRT3);
    vec3 ax = px - vec3(ai + 0.5, 0.0, 0.0), ay = py - vec3((aj + 0.5) * RELEVO_ALU_SQRT3, 0.0, 0.0);
    vec3 bx = px - vec3(bi + 1.0, 0.0, 0.0), by = py - vec3((bj + 1.0) * RELEVO_ALU_SQRT3, 0.0, 0.0);
    bool pickA = ax.x * ax.x + ay.x * ay.x < bx.x * bx.x + by.x * by.x;
    id = pickA ? relevo_cellHash(2.0 * ai, 2.0 * aj) : relevo_cellHash(2.0 * bi + 1.0, 2.0 * bj + 1.0);
    vec3 x = relevo_jetAbs(pickA ? ax : bx), y = relevo_jetAbs(pickA ? ay : by);
    return vec3(0.5, 0.0, 0.0) - relevo_jetMax(x, x * 0.5 + y * (0.5 * RELEVO_ALU_SQRT3));
}
void node_hex_tiles_jet(mat3x2 uv, float scale, float gap, float bevel, out vec3 fac, out vec3 distance_, out vec3 id) {
    float tile;
    distance_ = relevo_hexDistance(relevo_jetAt(uv, 0), relevo_jetAt(uv, 1), scale, tile);
    id = vec3(tile, 0.0, 0.0);
    fac = 0.5 * gap + bevel > 0.5 * gap ? relevo_smoothstepOfJet(0.5 * gap, 0.5 * gap + bevel, distance_)
                      : vec3(distance_.x < 0.5 * gap ? 0.0 : 1.0, 0.0, 0.0);
}
void node_hex_tiles(vec2 uv, float scale, float gap, float bevel, out float fac, out float distance_, out float id) {
    vec3 f, d, i;
    node_hex_tiles_jet(relevo_jetConstant(uv), scale, gap, bevel, f, d, i);
    fac = f.x;
    distance_ = d.x;
    id = i.x;
}
