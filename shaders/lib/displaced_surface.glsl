// The displaced surface P(u, v) = S(u, v) + H · h(u, v) · N(u, v), for normals by differences and POM hits.
// Needs lib/surface.glsl and the material (relevo_displacement) before it.
uniform float u_heightScale;  // H: the material's height scale

vec3 relevo_displacedPoint(vec2 uv) {
    vec3 position, du, dv, normal;
    relevo_surface(uv, position, du, dv, normal);
    return position + u_heightScale * relevo_displacement(position, uv, normal) * normal;
}

// The thesis's per-pixel normal: forward differences of step epsilon in (u, v), so the displaced
// point, its derivatives and the unit normal at uv (the undisplaced normal where the surface is
// degenerate, as at the sphere's poles). The three evaluations run in a loop so that the driver
// compiles one copy of the graph, not three.
void relevo_differenceFrame(vec2 uv, float epsilon, vec3 fallbackNormal, out vec3 point, out vec3 pu, out vec3 pv,
                            out vec3 normal) {
    vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = relevo_displacedPoint(uv + epsilon * vec2(k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0));
    point = p[0];
    pu = (p[1] - p[0]) / epsilon;
    pv = (p[2] - p[0]) / epsilon;
    vec3 c = cross(p[1] - p[0], p[2] - p[0]);
    float len = length(c);
    normal = len > 1e-20 ? c / len : fallbackNormal;
}

vec3 relevo_differenceNormal(vec2 uv, float epsilon, vec3 fallbackNormal) {
    vec3 point, pu, pv, normal;
    relevo_differenceFrame(uv, epsilon, fallbackNormal, point, pu, pv, normal);
    return normal;
}

// The displacement h, the displaced point, its derivatives along u and v and its exact unit normal at
// uv, from one jet evaluation of the graph (docs/MATH.md, "Derivatives of the node library and the exact displaced
// normal"). Along the unit frame P_T = a1 T + c1 N and P_B = a2 B + c2 N with a_i = 1 + H h k_i and
// c_i = H dh/dt_i, so P_T × P_B = a1 a2 N − a2 c1 T − a1 c2 B: no division, defined at the poles.
float relevo_analyticFrame(vec2 uv, out vec3 point, out vec3 pu, out vec3 pv, out vec3 normal) {
    vec3 position, baseNormal, tangent, binormal;
    vec2 metric, curvature;
    relevo_surfaceFrame(uv, position, baseNormal, tangent, binormal, metric, curvature);
    // d(uv)/dT = (1/|Su|, 0): unbounded near a pole, where a graph that reads uv is itself singular;
    // at the pole itself (|Sv| = 0) taken as 0, as the CPU reference does.
    vec2 uvRate = vec2(metric.x > 0.0 ? 1.0 / metric.x : 0.0, metric.y > 0.0 ? 1.0 / metric.y : 0.0);
    vec3 h = relevo_displacementJet(mat3(position, tangent, binormal),
                                    mat3x2(uv, vec2(uvRate.x, 0.0), vec2(0.0, uvRate.y)),
                                    mat3(baseNormal, curvature.x * tangent, curvature.y * binormal));
    float a1 = 1.0 + u_heightScale * h.x * curvature.x, a2 = 1.0 + u_heightScale * h.x * curvature.y;
    vec2 c = u_heightScale * h.yz;
    point = position + u_heightScale * h.x * baseNormal;
    pu = metric.x * (a1 * tangent + c.x * baseNormal);
    pv = metric.y * (a2 * binormal + c.y * baseNormal);
    vec3 n = a1 * a2 * baseNormal - a2 * c.x * tangent - a1 * c.y * binormal;
    float len = length(n);
    normal = len > 0.0 ? n / len : baseNormal;
    return h.x;
}

// A tangent-space normal (from a normal map, components in [-1, 1]) to object space, with the
// orthonormal frame T = Su/|Su|, B = N × T.
vec3 relevo_tangentToObject(vec3 tangentNormal, vec3 du, vec3 normal) {
    vec3 t = normalize(du - dot(du, normal) * normal);
    vec3 b = cross(normal, t);
    return normalize(tangentNormal.x * t + tangentNormal.y * b + tangentNormal.z * normal);
}
