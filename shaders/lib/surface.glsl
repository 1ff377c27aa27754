// Parametric base surfaces (docs/THESIS.md, "Parametric surfaces"; docs/MATH.md, "Frames on a
// parametric surface"), the GLSL twin of core/surface.cpp. u, v in [0,1]; derivatives are with
// respect to u and v.
//
// Uniforms:
//   u_surface       0 sphere, 1 cylinder, 2 torus, 3 plane (the order of relevo::SurfaceKind)
//   u_surfaceShape  packed by relevo::surfaceShapeUniform (core/surface.h):
//                     sphere   (radius, 0, 0, 0)
//                     cylinder (radius, height, 0, 0)
//                     torus    (major radius R, minor (tube) radius r, 0, 0)
//                     plane    (size, 0, 0, 0)
//                   i.e. x = radius / torus major R / plane size, y = cylinder height / torus minor r.
//
// Mappings (s, t are the thesis's angles):
//   sphere   s = pi u,  t = 2 pi v: S = r (sin s cos t, sin s sin t, cos s),  N = S / r
//   cylinder s = 2 pi u, t = v:     S = (r cos s, r sin s, h t - h/2),        N = (cos s, sin s, 0)
//   torus    s = 2 pi u, t = 2 pi v: S = ((R + r cos t) cos s, (R + r cos t) sin s, r sin t),
//                                   N = (cos t cos s, cos t sin s, sin t)
//   plane    S = (size (u - 1/2), size (v - 1/2), 0),                         N = (0, 0, 1)
// Normals are the closed forms (exact at the sphere poles, where dv = 0). For every surface
// du x dv points along +N (outward), so patches counter-clockwise in (u, v) face outward.
#ifndef RELEVO_LIB_SURFACE_GLSL
#define RELEVO_LIB_SURFACE_GLSL

uniform int u_surface;
uniform vec4 u_surfaceShape;

const float relevo_surfacePi = 3.14159265358979;
const float relevo_surfaceTwoPi = 6.28318530717959;

void relevo_surface(vec2 uv, out vec3 position, out vec3 du, out vec3 dv, out vec3 normal) {
    if (u_surface == 0) {
        float r = u_surfaceShape.x;
        float s = relevo_surfacePi * uv.x;
        float t = relevo_surfaceTwoPi * uv.y;
        float ss = sin(s), cs = cos(s), st = sin(t), ct = cos(t);
        normal = vec3(ss * ct, ss * st, cs);
        position = r * normal;
        du = (relevo_surfacePi * r) * vec3(cs * ct, cs * st, -ss);
        dv = (relevo_surfaceTwoPi * r) * vec3(-ss * st, ss * ct, 0.0);
    } else if (u_surface == 1) {
        float r = u_surfaceShape.x;
        float h = u_surfaceShape.y;
        float s = relevo_surfaceTwoPi * uv.x;
        float ss = sin(s), cs = cos(s);
        position = vec3(r * cs, r * ss, h * uv.y - 0.5 * h);
        du = (relevo_surfaceTwoPi * r) * vec3(-ss, cs, 0.0);
        dv = vec3(0.0, 0.0, h);
        normal = vec3(cs, ss, 0.0);
    } else if (u_surface == 2) {
        float R = u_surfaceShape.x;
        float r = u_surfaceShape.y;
        float s = relevo_surfaceTwoPi * uv.x;
        float t = relevo_surfaceTwoPi * uv.y;
        float ss = sin(s), cs = cos(s), st = sin(t), ct = cos(t);
        float w = R + r * ct;
        position = vec3(w * cs, w * ss, r * st);
        du = (relevo_surfaceTwoPi * w) * vec3(-ss, cs, 0.0);
        dv = (relevo_surfaceTwoPi * r) * vec3(-st * cs, -st * ss, ct);
        normal = vec3(ct * cs, ct * ss, st);
    } else {
        float size = u_surfaceShape.x;
        position = vec3(size * (uv.x - 0.5), size * (uv.y - 0.5), 0.0);
        du = vec3(size, 0.0, 0.0);
        dv = vec3(0.0, size, 0.0);
        normal = vec3(0.0, 0.0, 1.0);
    }
}

// dN/du and dN/dv, for exact displaced normals: Pu = Su + H (dh/du) N + H h Nu (docs/MATH.md,
// "Displaced surfaces and their normals").
void relevo_surfaceNormalDerivatives(vec2 uv, out vec3 normalDu, out vec3 normalDv) {
    if (u_surface == 0) {
        float s = relevo_surfacePi * uv.x;
        float t = relevo_surfaceTwoPi * uv.y;
        float ss = sin(s), cs = cos(s), st = sin(t), ct = cos(t);
        normalDu = relevo_surfacePi * vec3(cs * ct, cs * st, -ss);
        normalDv = relevo_surfaceTwoPi * vec3(-ss * st, ss * ct, 0.0);
    } else if (u_surface == 1) {
        float s = relevo_surfaceTwoPi * uv.x;
        normalDu = relevo_surfaceTwoPi * vec3(-sin(s), cos(s), 0.0);
        normalDv = vec3(0.0);
    } else if (u_surface == 2) {
        float s = relevo_surfaceTwoPi * uv.x;
        float t = relevo_surfaceTwoPi * uv.y;
        float ss = sin(s), cs = cos(s), st = sin(t), ct = cos(t);
        normalDu = (relevo_surfaceTwoPi * ct) * vec3(-ss, cs, 0.0);
        normalDv = relevo_surfaceTwoPi * vec3(-st * cs, -st * ss, ct);
    } else {
        normalDu = vec3(0.0);
        normalDv = vec3(0.0);
    }
}

// The unit frame of the surface at uv, for jets and exact normals (docs/MATH.md, "Derivatives of the
// node library and the exact displaced normal"): T = Su/|Su| and B = Sv/|Sv| are orthonormal on
// Relevo's surfaces with T × B = N; metric = (|Su|, |Sv|); they are principal directions, so
// dN/dT = curvature.x · T and dN/dB = curvature.y · B. Closed forms: T and B stay defined at the
// sphere's poles, where |Sv| = 0.
void relevo_surfaceFrame(vec2 uv, out vec3 position, out vec3 normal, out vec3 tangent, out vec3 binormal,
                         out vec2 metric, out vec2 curvature) {
    if (u_surface == 0) {
        float r = u_surfaceShape.x;
        float s = relevo_surfacePi * uv.x;
        float t = relevo_surfaceTwoPi * uv.y;
        float ss = sin(s), cs = cos(s), st = sin(t), ct = cos(t);
        normal = vec3(ss * ct, ss * st, cs);
        position = r * normal;
        tangent = vec3(cs * ct, cs * st, -ss);
        binormal = vec3(-st, ct, 0.0);
        metric = vec2(relevo_surfacePi * r, relevo_surfaceTwoPi * r * abs(ss));
        curvature = vec2(1.0 / r);
    } else if (u_surface == 1) {
        float r = u_surfaceShape.x;
        float h = u_surfaceShape.y;
        float s = relevo_surfaceTwoPi * uv.x;
        float ss = sin(s), cs = cos(s);
        position = vec3(r * cs, r * ss, h * uv.y - 0.5 * h);
        normal = vec3(cs, ss, 0.0);
        tangent = vec3(-ss, cs, 0.0);
        binormal = vec3(0.0, 0.0, 1.0);
        metric = vec2(relevo_surfaceTwoPi * r, h);
        curvature = vec2(1.0 / r, 0.0);
    } else if (u_surface == 2) {
        float R = u_surfaceShape.x;
        float r = u_surfaceShape.y;
        float s = relevo_surfaceTwoPi * uv.x;
        float t = relevo_surfaceTwoPi * uv.y;
        float ss = sin(s), cs = cos(s), st = sin(t), ct = cos(t);
        float w = R + r * ct;
        position = vec3(w * cs, w * ss, r * st);
        normal = vec3(ct * cs, ct * ss, st);
        tangent = vec3(-ss, cs, 0.0);
        binormal = vec3(-st * cs, -st * ss, ct);
        metric = relevo_surfaceTwoPi * vec2(w, r);
        curvature = vec2(ct / w, 1.0 / r);
    } else {
        float size = u_surfaceShape.x;
        position = vec3(size * (uv.x - 0.5), size * (uv.y - 0.5), 0.0);
        normal = vec3(0.0, 0.0, 1.0);
        tangent = vec3(1.0, 0.0, 0.0);
        binormal = vec3(0.0, 1.0, 0.0);
        metric = vec2(size);
        curvature = vec2(0.0);
    }
}

// The same point for u or v = 0 and 1 where the surface closes on itself (sphere v; cylinder u;
// torus u and v): patches on both sides of a seam then compute bit-identical corners, positions and
// tessellation levels, so no crack opens along it. Only positions go through this, never the uv
// that is interpolated for shading.
vec2 relevo_surfaceWrap(vec2 uv) {
    bvec2 periodic = u_surface == 0 ? bvec2(false, true)
                   : u_surface == 1 ? bvec2(true, false)
                   : u_surface == 2 ? bvec2(true, true)
                                    : bvec2(false, false);
    return vec2(periodic.x && uv.x >= 1.0 ? uv.x - 1.0 : uv.x, periodic.y && uv.y >= 1.0 ? uv.y - 1.0 : uv.y);
}

// Upper bounds of |Su| and |Sv| over the whole surface (the metric's largest values): a patch of
// size (du, dv) lies within 0.5 (|Su|max du + |Sv|max dv) of its centre point.
vec2 relevo_surfaceMaxSpeed() {
    if (u_surface == 0) return vec2(relevo_surfacePi, relevo_surfaceTwoPi) * u_surfaceShape.x;
    if (u_surface == 1) return vec2(relevo_surfaceTwoPi * u_surfaceShape.x, u_surfaceShape.y);
    if (u_surface == 2) return relevo_surfaceTwoPi * vec2(u_surfaceShape.x + u_surfaceShape.y, u_surfaceShape.y);
    return vec2(u_surfaceShape.x);
}

// The largest principal curvature of the surface (how fast its normal turns per object unit).
float relevo_surfaceMaxCurvature() {
    if (u_surface == 0 || u_surface == 1) return 1.0 / u_surfaceShape.x;
    if (u_surface == 2) return 1.0 / max(min(u_surfaceShape.y, u_surfaceShape.x - u_surfaceShape.y), 1e-6);
    return 0.0;
}

#endif  // RELEVO_LIB_SURFACE_GLSL
