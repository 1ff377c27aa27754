// Tessellation spacing: fractional odd (smooth level changes).
layout(quads, fractional_odd_spacing, ccw) in;
