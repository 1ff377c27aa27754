// Image-based light from an equirectangular environment map (core/environment_map.h): diffuse from
// the map's nine spherical-harmonic coefficients per channel, specular from the mipmapped map.
// Directions are world space, z up; the map's middle column looks along +x, its top row is the
// zenith (core/spherical_harmonics.h, whose shBasis this file's basis repeats).
uniform int u_environment;              // 0: no environment light (the default: bit-identical to none)
uniform float u_environmentStrength;    // scales both parts
uniform mat3 u_environmentShR;          // red's coefficients of E/π: columns (Y00, Y1-1, Y10), (Y11, Y2-2, Y2-1), (Y20, Y21, Y22)
uniform mat3 u_environmentShG;
uniform mat3 u_environmentShB;
uniform sampler2D u_environmentMap;     // rows flipped on upload: texture v = 1 is the zenith; mipmapped
uniform vec2 u_environmentRotation;     // (cos, sin) of the map's turn about z, counter-clockwise seen from above

// A world direction in the map's own frame: turned back by the map's rotation.
vec3 relevo_environmentFrame(vec3 d) {
    vec2 cs = u_environmentRotation;
    return vec3(cs.x * d.x + cs.y * d.y, cs.x * d.y - cs.y * d.x, d.z);
}

// The map's texture coordinate of a unit direction in the map's frame.
vec2 relevo_environmentUv(vec3 d) {
    // atan(0, 0) is undefined in GLSL: straight up or down any azimuth does.
    float phi = abs(d.x) + abs(d.y) > 0.0 ? atan(d.y, d.x) : 0.0;
    return vec2(0.5 + phi * 0.15915494309, 0.5 + asin(clamp(d.z, -1.0, 1.0)) * 0.31830988618);
}

// The outgoing radiance of a white Lambertian surface with unit world normal: irradiance / π.
vec3 relevo_environmentDiffuse(vec3 normalWorld) {
    vec3 n = relevo_environmentFrame(normalWorld);
    vec3 b0 = vec3(0.28209479177, 0.48860251190 * n.y, 0.48860251190 * n.z);
    vec3 b1 = vec3(0.48860251190 * n.x, 1.09254843059 * n.x * n.y, 1.09254843059 * n.y * n.z);
    vec3 b2 = vec3(0.31539156525 * (3.0 * n.z * n.z - 1.0), 1.09254843059 * n.x * n.z, 0.54627421530 * (n.x * n.x - n.y * n.y));
    vec3 e = vec3(dot(u_environmentShR[0], b0) + dot(u_environmentShR[1], b1) + dot(u_environmentShR[2], b2),
                  dot(u_environmentShG[0], b0) + dot(u_environmentShG[1], b1) + dot(u_environmentShG[2], b2),
                  dot(u_environmentShB[0], b0) + dot(u_environmentShB[1], b1) + dot(u_environmentShB[2], b2));
    return max(e, vec3(0.0));  // nine coefficients can ring below zero opposite a bright sun
}

// The map seen along unit world direction r, blurred to a Phong lobe of this exponent: the mip level whose
// texels are as wide as the angle where cos^shininess falls to one half (a box-filtered chain stands
// in for a prefiltered one).
vec3 relevo_environmentSpecular(vec3 r, float shininess) {
    float halfAngle = acos(pow(0.5, 1.0 / max(shininess, 1.0)));
    float texelAngle = 6.28318530718 / float(textureSize(u_environmentMap, 0).x);
    float lod = clamp(log2(max(2.0 * halfAngle / texelAngle, 1.0)), 0.0, float(textureQueryLevels(u_environmentMap) - 1));
    return textureLod(u_environmentMap, relevo_environmentUv(relevo_environmentFrame(r)), lod).rgb;
}
