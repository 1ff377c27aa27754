// Instance layout (benchmark Table 2): instance i of N sits on a k×k grid, k = ceil(sqrt(N)), in the
// world xy-plane, centred on the origin, u_instanceSpacing apart. Instance 0 of 1 is at the origin.
uniform int u_instanceCount;
uniform float u_instanceSpacing;

vec3 relevo_instanceOffset(int instance) {
    int k = int(ceil(sqrt(float(max(u_instanceCount, 1)))));
    vec2 cell = vec2(float(instance % k), float(instance / k)) - 0.5 * float(k - 1);
    return vec3(cell * u_instanceSpacing, 0.0);
}
