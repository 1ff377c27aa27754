// vertex, tessellation or fragment shaders. Put it after your #version 450 line; it has no main.
//
//   float relevo_displacement(vec3 posObject, vec2 uv, vec3 normalObject)
//       h, the displacement along the normal: a point moves to posObject + H * h * normalObject
//       (H = u_heightScale of the programs, a setting in uniforms.json).
//   vec3 relevo_displacementJet(mat3 posObject, mat3x2 uv, mat3 normalObject)
//       h with its derivatives along two tangents: each argument is a jet, column 0 the value,
//       columns 1 and 2 its derivatives along tangent 1 and 2 (e.g. d/du and d/dv); the result is
//       (h, dh/dt1, dh/dt2). For the gradient along the surface pass the surface's derivatives.
//   vec3 relevo_baseColor(vec3 posObject, vec2 uv, vec3 normalObject)
//       the base colour, linear RGB.
//   (relevo_probe / relevo_probeJet: the displacement padded to vec3; for tests.)
// Inputs: posObject the undisplaced object-space surface point, uv its surface coordinates in [0, 1]^2,
// normalObject its unit object-space normal.
//
// Uniforms it declares (values: uniforms.json, materialLibrary.uniforms):
