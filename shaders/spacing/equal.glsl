// Tessellation spacing: equal (the thesis's choice).
layout(quads, equal_spacing, ccw) in;
