// Tessellation spacing of triangle patches (meshes): fractional odd (smooth level changes).
layout(triangles, fractional_odd_spacing, ccw) in;
