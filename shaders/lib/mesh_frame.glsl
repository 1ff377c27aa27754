// The frame of a displaced triangle mesh at a point (docs/MATH.md, "Displaced meshes"). The mesh is
// P = S + H · h · D: S the flat triangle, D the interpolated displacement direction. Along the unit
// tangents T, B of the shading frame (the interpolated normal N and tangent), the point moves by
// T + H · (dh/dT) · D and B + H · (dh/dB) · D, where the triangle's flatness and the slow turn of D
// are neglected; with D ≈ N the normal is N − H · (dh/dT · T + dh/dB · B), normalised. dh/dT and
// dh/dB come from one jet evaluation of the graph (or the thesis's forward differences), the graph
// seeing the position move by T and the uv by the triangle's uv rate along T.
// Needs the material and the normals choice before it.
#ifndef RELEVO_LIB_MESH_FRAME_GLSL
#define RELEVO_LIB_MESH_FRAME_GLSL

uniform float u_heightScale;

// d(uv) per object unit along dir, for the triangle P(u, v) with ∂P/∂u = pu, ∂P/∂v = pv: the least
// squares solution of pu · du + pv · dv = dir; zero where the uvs are degenerate.
vec2 relevo_meshUvRate(vec3 pu, vec3 pv, vec3 dir) {
    float a = dot(pu, pu), b = dot(pu, pv), c = dot(pv, pv);
    float det = a * c - b * b;
    if (!(det > 1e-12 * a * c) || det <= 0.0) return vec2(0.0);
    vec2 r = vec2(dot(pu, dir), dot(pv, dir));
    return vec2(c * r.x - b * r.y, a * r.y - b * r.x) / det;
}

// The orthonormal shading frame from the interpolated normal and tangent (w: the bitangent's sign).
void relevo_meshTangentFrame(vec3 normal, vec4 tangent, out vec3 n, out vec3 t, out vec3 b) {
    n = normalize(normal);
    vec3 along = tangent.xyz - dot(tangent.xyz, n) * n;
    if (length(along) < 1e-6) along = abs(n.x) < 0.9 ? cross(n, vec3(1.0, 0.0, 0.0)) : cross(n, vec3(0.0, 1.0, 0.0));
    t = normalize(along);
    b = (tangent.w < 0.0 ? -1.0 : 1.0) * cross(n, t);
}

// h at the point and the displaced mesh's unit normal there. The differences take their three
// evaluations in a loop, so the driver compiles one copy of the graph.
float relevo_meshDisplacedNormal(vec3 position, vec2 uv, vec3 direction, vec3 n, vec3 t, vec3 b, vec3 pu, vec3 pv,
                                 float epsilon, out vec3 normal) {
    vec2 uvT = relevo_meshUvRate(pu, pv, t), uvB = relevo_meshUvRate(pu, pv, b);
    vec3 h;
    if (RELEVO_NORMAL_SOURCE == 0) {
        float s[3];
        for (int k = 0; k < 3; ++k) {
            float e = k == 0 ? 0.0 : epsilon;
            s[k] = relevo_displacement(position + e * (k == 1 ? t : b), uv + e * (k == 1 ? uvT : uvB), direction);
        }
        h = vec3(s[0], (s[1] - s[0]) / epsilon, (s[2] - s[0]) / epsilon);
    } else {
        // Exact (the baked normal map is over a parametric surface's uvs, not the mesh's: it is not used).
        h = relevo_displacementJet(mat3(position, t, b), mat3x2(uv, uvT, uvB), mat3(direction, vec3(0.0), vec3(0.0)));
    }
    normal = normalize(n - u_heightScale * (h.y * t + h.z * b));
    return h.x;
}

#endif  // RELEVO_LIB_MESH_FRAME_GLSL
