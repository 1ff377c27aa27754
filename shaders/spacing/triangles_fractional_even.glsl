// Tessellation spacing of triangle patches (meshes): fractional even (smooth level changes).
layout(triangles, fractional_even_spacing, ccw) in;
