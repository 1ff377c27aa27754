// Tessellation spacing of triangle patches (meshes): equal (the thesis's choice).
layout(triangles, equal_spacing, ccw) in;
