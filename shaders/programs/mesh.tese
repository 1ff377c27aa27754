#version 450 core
// A displaced mesh triangle: the corners' attributes interpolated at the tessellation point, which
// moves along the interpolated displacement direction by H · h. Coincident vertices share their
// direction (core/mesh.h), the interpolation is `precise` and symmetric in the two end points of an
// edge, so the triangles on either side of a seam or a hard edge put the same points on it, and no
// crack opens there (unless the graph reads uv and the uvs jump at the seam: then h itself jumps).
#pragma relevo triangle_spacing
#pragma relevo include "lib/transform.glsl"
#pragma relevo material

in vec3 tcPosition[];
in vec3 tcNormal[];
in vec2 tcUv[];
in vec4 tcTangent[];
in vec3 tcDirection[];
patch in vec3 tcPu;
patch in vec3 tcPv;
out vec3 tePosObject;  // the undisplaced point
out vec3 teNormal;
out vec2 teUv;
out vec4 teTangent;
out vec3 teDirection;
out vec3 tePosWorld;
flat out vec3 tePu;
flat out vec3 tePv;

uniform float u_heightScale;

void main() {
    precise vec3 w = gl_TessCoord;
    precise vec3 position = w.x * tcPosition[0] + w.y * tcPosition[1] + w.z * tcPosition[2];
    precise vec3 direction = w.x * tcDirection[0] + w.y * tcDirection[1] + w.z * tcDirection[2];
    precise vec2 uv = w.x * tcUv[0] + w.y * tcUv[1] + w.z * tcUv[2];
    vec3 d = normalize(direction);
    float h = relevo_displacement(position, uv, d);
    precise vec3 displaced = position + (u_heightScale * h) * d;
    vec3 world = (u_model * vec4(displaced, 1.0)).xyz;
    tePosObject = position;
    teNormal = w.x * tcNormal[0] + w.y * tcNormal[1] + w.z * tcNormal[2];
    teUv = uv;
    teTangent = w.x * tcTangent[0] + w.y * tcTangent[1] + w.z * tcTangent[2];
    teDirection = d;
    tePosWorld = world;
    tePu = tcPu;
    tePv = tcPv;
    gl_Position = u_viewProjection * vec4(world, 1.0);
}
