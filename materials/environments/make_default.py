#!/usr/bin/env python3
"""Writes default.hdr, Relevo's shipped environment map: a 128 x 64 equirectangular Radiance RGBE
image of a clear sky (deep blue at the zenith, pale at the horizon), a small sun and a dim ground.

Made here, not downloaded: run `python3 make_default.py` in this folder to write it again (the
output is the same bytes every time). The mapping is core/spherical_harmonics.h's: z up, column u
looks along azimuth 2*pi*(u - 1/2) from +x towards +y, the top row is the zenith. The sun sits in
the direction of the default light, core/render_settings.h's lightDirection (0.4, 0.5, 0.77), so
the map's highlight and the directional light's agree. Values are linear radiance.
"""
import math
import struct

WIDTH, HEIGHT = 128, 64
SUN = (0.4, 0.5, 0.77)
SUN_RADIUS_DEGREES = 3.0
# Modest: the directional light is this sun's main highlight already; the map adds a soft glint.
SUN_RADIANCE = (6.0, 5.5, 4.5)
# A fill light beside the directional key light: the sky about as bright as the key light's ambient
# (core/render_settings.h's 0.15), so lit sides do not wash out in the preview's 8-bit images; the
# ground as bright as a grey-brown ground of albedo ~0.2 lit by that key light (irradiance ~1) would be.
ZENITH = (0.05, 0.10, 0.26)
HORIZON = (0.22, 0.25, 0.30)
GROUND = (0.20, 0.17, 0.14)


def normalised(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def radiance(d):
    x, y, z = d
    sun = normalised(SUN)
    cos_sun = max(-1.0, min(1.0, x * sun[0] + y * sun[1] + z * sun[2]))
    angle = math.degrees(math.acos(cos_sun))
    if z >= 0.0:
        t = z ** 0.5  # the horizon's pale band is narrow, the blue takes most of the sky
        sky = tuple(h + (zc - h) * t for h, zc in zip(HORIZON, ZENITH))
    else:
        t = min(1.0, -z * 8.0)  # a quick blend from the horizon down to the ground's colour
        sky = tuple(h * (1.0 - t) + g * t for h, g in zip(HORIZON, GROUND))
    glow = 0.25 * math.exp(-angle / 12.0)  # the bright sky around the sun
    sky = tuple(c + glow * s / SUN_RADIANCE[0] for c, s in zip(sky, SUN_RADIANCE))
    if angle < SUN_RADIUS_DEGREES:
        edge = min(1.0, (SUN_RADIUS_DEGREES - angle) / 1.0)  # one degree of soft edge
        sky = tuple(c + edge * s for c, s in zip(sky, SUN_RADIANCE))
    return sky


def rgbe(rgb):
    v = max(rgb)
    if v < 1e-32:
        return bytes((0, 0, 0, 0))
    mantissa, exponent = math.frexp(v)
    scale = mantissa * 256.0 / v
    return bytes([min(255, int(c * scale)) for c in rgb] + [exponent + 128])


def scanline(pixels):
    # The "new" run-length format: a 4-byte marker, then each channel as literal runs of <= 128 bytes.
    out = bytearray((2, 2, WIDTH >> 8, WIDTH & 255))
    for channel in range(4):
        values = bytes(p[channel] for p in pixels)
        for start in range(0, len(values), 128):
            chunk = values[start:start + 128]
            out.append(len(chunk))
            out += chunk
    return bytes(out)


def main():
    rows = []
    for j in range(HEIGHT):
        theta = math.pi * (j + 0.5) / HEIGHT
        row = []
        for i in range(WIDTH):
            phi = 2.0 * math.pi * ((i + 0.5) / WIDTH - 0.5)
            d = (math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta))
            row.append(rgbe(radiance(d)))
        rows.append(scanline(row))
    header = (b"#?RADIANCE\n# Relevo's default environment, written by materials/environments/make_default.py\n"
              b"FORMAT=32-bit_rle_rgbe\n\n" + f"-Y {HEIGHT} +X {WIDTH}\n".encode())
    with open("default.hdr", "wb") as f:
        f.write(header + b"".join(rows))


if __name__ == "__main__":
    main()
