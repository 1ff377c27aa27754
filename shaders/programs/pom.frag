#version 450 core
// Parallax occlusion mapping (Tatarchuk 2006) matched to the tessellated shape (docs/MATH.md,
// "Matching POM to tessellation"): a linear search along the view ray with a view-dependent sample
// count, one secant refinement, optional soft self-shadowing. uv offsets divide by the surface
// metric (|Su|, |Sv|) so the apparent depth equals the tessellated variant's.
#pragma relevo include "lib/surface.glsl"
#pragma relevo include "lib/transform.glsl"
#pragma relevo include "lib/lighting.glsl"
#pragma relevo include "lib/instances.glsl"
#pragma relevo normals
#pragma relevo pom_height
#pragma relevo material
#pragma relevo include "lib/displaced_surface.glsl"

in vec2 teUv;
in vec3 tePosWorld;
flat in int teInstance;
out vec4 fragColor;

uniform vec2 u_heightRange;         // (hmin, hmax) of the bake; the texture holds (h − hmin) / (hmax − hmin)
uniform vec2 u_shellRange;          // guaranteed bounds of h (interval analysis): the march runs between them
uniform sampler2D u_heightTexture;  // baked over the uv domain
uniform int u_pomMinSamples;
uniform int u_pomMaxSamples;
uniform int u_pomSoftShadows;       // 0 or 1
uniform float u_normalEpsilon;
uniform sampler2D u_normalMap;
uniform int u_shading;              // 0: lit, 1: object-space normal as colour, 2: the shaded point's uv

const int RELEVO_POM_SAMPLE_LIMIT = 256;  // bounds the loop whatever the uniforms say

// The march leaves [0, 1] in u near the sphere's poles; going on straight over a pole is
// (−u, v + ½) or (2 − u, v + ½). Without this the frame flips (du × dv ∝ sin πu < 0) and the
// height comes from the opposite pole through GL_REPEAT.
vec2 relevo_pomWrap(vec2 uv) {
    if (u_surface == 0) {
        if (uv.x < 0.0) return vec2(-uv.x, uv.y + 0.5);
        if (uv.x > 1.0) return vec2(2.0 - uv.x, uv.y + 0.5);
    }
    return uv;
}

float relevo_pomHeight(vec2 uv) {
    if (RELEVO_POM_HEIGHT_SOURCE == 1) {
        vec3 position, du, dv, normal;
        relevo_surface(uv, position, du, dv, normal);
        return relevo_displacement(position, uv, normal);
    }
    return mix(u_heightRange.x, u_heightRange.y, texture(u_heightTexture, uv).r);
}

// Depth of the relief below the shell's top at uv, as a fraction of the shell (0 top, 1 bottom).
float relevo_reliefDepth(vec2 uv, float range) {
    return (u_shellRange.y - relevo_pomHeight(uv)) / range;
}

void main() {
    vec2 uv0 = teUv;
    vec3 position, du, dv, normal;
    relevo_surface(uv0, position, du, dv, normal);
    vec3 tangent = normalize(du), binormal = normalize(dv);  // Relevo's surfaces are orthogonal in (u, v)
    vec2 metric = vec2(length(du), max(length(dv), 1e-6));

    vec3 top = position + u_heightScale * u_shellRange.y * normal;
    vec3 eyeObject = (u_modelInverse * vec4(u_cameraWorld - relevo_instanceOffset(teInstance), 1.0)).xyz;
    vec3 view = normalize(eyeObject - top);
    vec3 v = vec3(dot(view, tangent), dot(view, binormal), dot(view, normal));

    float range = u_shellRange.y - u_shellRange.x;
    vec2 uvHit = uv0;
    float depthHit = 0.0;
    if (range > 0.0 && u_heightScale > 0.0) {
        // The whole march, from the top to the bottom of the relief, in uv (away from the eye).
        vec2 uvSpan = u_heightScale * range * (v.xy / metric) / max(v.z, 0.05);
        int samples = int(round(mix(float(u_pomMaxSamples), float(u_pomMinSamples), clamp(abs(v.z), 0.0, 1.0))));
        samples = clamp(samples, 1, RELEVO_POM_SAMPLE_LIMIT);
        float stepDepth = 1.0 / float(samples);
        // Sample 0 is the top of the march; one call site for all (one copy of a graph height).
        float prevRay = 0.0, prevSurface = 0.0;
        float ray = 0.0, surface = 0.0;
        bool hit = false;
        for (int i = 0; i <= samples && !hit; ++i) {
            ray = float(i) * stepDepth;
            surface = relevo_reliefDepth(relevo_pomWrap(uv0 - uvSpan * ray), range);
            if (ray >= surface) hit = true;
            else {
                prevRay = ray;
                prevSurface = surface;
            }
        }
        depthHit = ray;
        if (hit && ray > 0.0) {
            // Secant step between the last sample above the relief and the first below it.
            float above = prevSurface - prevRay, below = ray - surface;
            float t = above / max(above + below, 1e-6);
            depthHit = mix(prevRay, ray, clamp(t, 0.0, 1.0));
        }
        uvHit = relevo_pomWrap(uv0 - uvSpan * depthHit);
    }

    vec3 hitPosition, hitDu, hitDv, hitNormal;
    relevo_surface(uvHit, hitPosition, hitDu, hitDv, hitNormal);
    // The hit's normal and displaced point; with analytic normals both come from one jet evaluation.
    vec3 normalObject, hitPoint;
    if (RELEVO_NORMAL_SOURCE == 2) {
        vec3 pu, pv;
        relevo_analyticFrame(uvHit, hitPoint, pu, pv, normalObject);
    } else {
        normalObject = RELEVO_NORMAL_SOURCE == 1
            ? relevo_tangentToObject(texture(u_normalMap, uvHit).xyz * 2.0 - 1.0, hitDu, hitNormal)
            : relevo_differenceNormal(uvHit, u_normalEpsilon, hitNormal);
        hitPoint = hitPosition + u_heightScale * relevo_pomHeight(uvHit) * hitNormal;
    }
    if (u_shading == 2) {
        fragColor = vec4(uvHit, 0.0, 1.0);
        return;
    }
    if (u_shading == 1) {
        fragColor = vec4(normalObject * 0.5 + 0.5, 1.0);
        return;
    }

    float shadow = 1.0;
    vec3 lightObject = normalize(transpose(mat3(u_model)) * u_lightDirection);
    vec3 l = vec3(dot(lightObject, tangent), dot(lightObject, binormal), dot(lightObject, normal));
    if (u_pomSoftShadows == 1 && range > 0.0 && l.z > 0.0) {
        // March from the hit toward the light; the deepest blocker, weighted by nearness, darkens.
        vec2 lightSpan = u_heightScale * range * (l.xy / metric) / max(l.z, 0.05);
        float occlusion = 0.0;
        const int shadowSamples = 8;
        for (int k = 1; k <= shadowSamples; ++k) {
            float f = float(k) / float(shadowSamples);
            float rayDepth = depthHit * (1.0 - f);
            float blocker = rayDepth - relevo_reliefDepth(relevo_pomWrap(uvHit + lightSpan * depthHit * f), range);
            occlusion = max(occlusion, blocker * (1.0 - f) * 4.0);
        }
        shadow = 1.0 - clamp(occlusion, 0.0, 1.0);
    }
    vec3 hitWorld = (u_model * vec4(hitPoint, 1.0)).xyz + relevo_instanceOffset(teInstance);
    vec3 base = relevo_baseColor(hitPosition, uvHit, hitNormal);
    fragColor = vec4(relevo_phong(u_normalMatrix * normalObject, hitWorld, base, shadow), 1.0);
}
