// Tessellation spacing: fractional even (smooth level changes).
layout(quads, fractional_even_spacing, ccw) in;
