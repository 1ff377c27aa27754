// Phong lighting as in the thesis, modulated by the material's base colour, plus the environment's
// light where u_environment is set (lib/environment.glsl).
#pragma relevo include "lib/environment.glsl"
uniform vec3 u_lightDirection;  // towards the light, world space, normalised
uniform float u_ambient;        // ambient fraction of the base colour
uniform float u_specular;       // specular intensity
uniform float u_shininess;      // Phong exponent (the thesis: 75 for maps, 200 for procedural)

vec3 relevo_phong(vec3 normalWorld, vec3 posWorld, vec3 baseColor, float shadow) {
    vec3 n = normalize(normalWorld);
    vec3 l = normalize(u_lightDirection);
    vec3 v = normalize(u_cameraWorld - posWorld);
    vec3 r = reflect(-l, n);
    float diffuse = max(dot(n, l), 0.0);
    float specular = diffuse > 0.0 ? u_specular * pow(max(dot(r, v), 0.0), u_shininess) : 0.0;
    vec3 color = baseColor * (u_ambient + shadow * diffuse) + shadow * vec3(specular);
    // A uniform branch, not a blend: with u_environment 0 the pixels are the thesis's, bit for bit.
    // The environment is not shadowed (POM's shadow is the directional light's).
    if (u_environment != 0) {
        vec3 e = baseColor * relevo_environmentDiffuse(n) + u_specular * relevo_environmentSpecular(reflect(-v, n), u_shininess);
        color += u_environmentStrength * e;
    }
    return color;
}
