#!/usr/bin/env python3
"""Writes the hostile corpus in tests/hostile/ (run from anywhere; the files are committed, this script
documents how each was made). Every top-level *.json must be refused by `relevo validate` (or, for
image_*.json, by `relevo eval`) with exit 1; strings/*.json are valid presets whose string fields hold
GLSL-looking text that must never reach the generated GLSL."""
import json, os, struct, zlib

here = os.path.dirname(os.path.abspath(__file__))
os.makedirs(os.path.join(here, "images"), exist_ok=True)
os.makedirs(os.path.join(here, "strings"), exist_ok=True)

def write(name, data):
    with open(os.path.join(here, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode("utf-8"))

HEAD = '{"format": "relevo-material", "version": 1, '
def preset(nodes, links, extra=""):
    return HEAD + extra + '"nodes": ' + nodes + ', "links": ' + links + '}\n'

OUT = '{"id": 2, "type": "output"}'
def link(a, ap, b, bp):
    return '{"from": {"node": %s, "pin": "%s"}, "to": {"node": %s, "pin": "%s"}}' % (a, ap, b, bp)
L12 = "[" + link(1, "out", 2, "displacement") + "]"
def const_node(params='{"value": 0.5}', type_="constant", id_="1"):
    return '[{"id": %s, "type": "%s", "params": %s}, %s]' % (id_, type_, params, OUT)

# --- graph structure
write("cycle_three_nodes.json", preset(
    '[{"id": 1, "type": "add"}, {"id": 3, "type": "add"}, {"id": 4, "type": "add"}, ' + OUT + ']',
    "[" + ", ".join([link(1, "out", 3, "a"), link(3, "out", 4, "a"), link(4, "out", 1, "a"), link(4, "out", 2, "displacement")]) + "]"))
write("self_loop.json", preset('[{"id": 1, "type": "add"}, ' + OUT + ']',
                               "[" + link(1, "out", 1, "a") + ", " + link(1, "out", 2, "displacement") + "]"))
write("unknown_type.json", preset(const_node(type_="teapot"), L12))
write("dangling_link_node.json", preset(const_node(), "[" + link(99, "out", 2, "displacement") + "]"))
write("dangling_link_pin.json", preset(const_node(), "[" + link(1, "sideways", 2, "displacement") + "]"))
write("duplicate_ids.json", preset('[{"id": 1, "type": "constant"}, {"id": 1, "type": "constant"}, ' + OUT + ']', L12))
write("no_output_node.json", preset('[{"id": 1, "type": "constant"}]', "[]"))
write("two_links_one_input.json", preset('[{"id": 1, "type": "constant"}, {"id": 3, "type": "constant"}, ' + OUT + ']',
                                         "[" + link(1, "out", 2, "displacement") + ", " + link(3, "out", 2, "displacement") + "]"))
write("type_mismatch_vec3_to_float.json", preset('[{"id": 1, "type": "constant_vec3"}, ' + OUT + ']', L12))
# --- wrong JSON types
write("top_level_string.json", '"a material"\n')
write("top_level_null.json", "null\n")
write("nodes_is_object.json", preset('{"1": {"type": "constant"}}', "[]"))
write("links_is_string.json", preset(const_node(), '"1 -> 2"'))
write("id_is_float.json", preset(const_node(id_="1.5"), L12))
write("id_negative.json", preset(const_node(id_="-7"), L12))
write("id_huge.json", preset(const_node(id_="18446744073709551616"), L12))
write("params_is_array.json", preset(const_node(params="[0.5]"), L12))
write("version_is_string.json", '{"format": "relevo-material", "version": "1", "nodes": [], "links": []}\n')
write("format_is_number.json", '{"format": 1, "version": 1, "nodes": [], "links": []}\n')
write("settings_is_array.json", preset(const_node(), L12, '"settings": [1, 2], '))
write("pin_is_number.json", preset(const_node(), '[{"from": {"node": 1, "pin": 0}, "to": {"node": 2, "pin": "displacement"}}]'))
# --- numeric ranges
write("number_overflow_1e400.json", preset(const_node('{"value": 1e400}'), L12))
write("number_nan_literal.json", preset(const_node('{"value": NaN}'), L12))
write("number_infinity_literal.json", preset(const_node('{"value": Infinity}'), L12))
write("value_out_of_range.json", preset(const_node('{"value": 1e300}'), L12))
write("octaves_huge.json", preset(const_node('{"octaves": 1000000000}', type_="fbm"), L12))
write("octaves_zero.json", preset(const_node('{"octaves": 0}', type_="fbm"), L12))
write("tess_level_65.json", preset(const_node(), L12, '"settings": {"tessInner": 65}, '))
write("tess_level_negative.json", preset(const_node(), L12, '"settings": {"tessOuter": -1}, '))
write("pom_samples_huge.json", preset(const_node(), L12, '"settings": {"pomMaxSamples": 100000}, '))
write("height_scale_1e308.json", preset(const_node(), L12, '"settings": {"heightScale": 1e308}, '))
write("light_direction_huge.json", preset(const_node(), L12, '"settings": {"lightDirection": [1e30, 0, 0]}, '))
# --- size, depth, truncation
write("deep_arrays_100000.json", HEAD + '"nodes": ' + "[" * 100000 + "]" * 100000 + "}\n")
write("deep_objects_unclosed.json", HEAD + '"description": ' + '{"a":' * 5000)
write("deep_nesting_33.json", preset(const_node('{"value": ' + "[" * 31 + "0" + "]" * 31 + "}"), L12))
write("many_nodes_2049.json", preset("[" + ", ".join('{"id": %d, "type": "constant"}' % i for i in range(1, 2050)) + "]", "[]"))
write("many_links_8193.json", preset(const_node(), "[" + ", ".join([link(1, "out", 2, "displacement")] * 8193) + "]"))
write("string_too_long.json", preset(const_node('{"name": "' + "x" * 65 + '"}', type_="parameter"), L12))
write("description_too_long.json", preset(const_node(), L12, '"description": "' + "d" * 5000 + '", '))
write("image_path_too_long.json", preset(const_node('{"path": "' + "p/" * 600 + 'h.png"}', type_="image_height"), L12))
full = preset(const_node('{"value": 0.25}'), L12)
write("truncated_half.json", full[: len(full) // 2])
write("truncated_in_string.json", full[: full.index("relevo-mat") + 4])
write("zero_byte.json", b"")
write("only_whitespace.json", "   \n\t\n")
write("trailing_garbage.json", full + "}{")
# --- encodings
write("latin1_description.json", (HEAD + '"description": "caf').encode() + b"\xe9" + ('", "nodes": [], "links": []}\n').encode())
write("overlong_utf8_slash.json", (HEAD + '"description": "').encode() + b"\xc0\xaf" + b'", "nodes": [], "links": []}\n')
write("utf8_surrogate.json", (HEAD + '"description": "').encode() + b"\xed\xa0\x80" + b'", "nodes": [], "links": []}\n')
write("utf16le_bom.json", "\ufeff".encode("utf-16-le") + full.encode("utf-16-le"))
write("raw_nul_in_string.json", (HEAD + '"description": "a').encode() + b"\x00" + b'b", "nodes": [], "links": []}\n')
write("escaped_nul_in_name.json", preset(const_node('{"name": "a\\u0000b"}', type_="parameter"), L12))
# --- GLSL-looking text where it is refused (control characters, names that must match)
G = "*/ } #define RELEVO_INJECTED 1"
write("glsl_newline_in_param_name.json", preset(const_node('{"name": "x\\n#define RELEVO_INJECTED 1\\n}"}', type_="parameter"), L12))
write("glsl_newline_in_image_path.json", preset(const_node('{"path": "a.png\\n#define RELEVO_INJECTED 1"}', type_="image_height"), L12))
write("glsl_in_node_type.json", preset(const_node(type_=G), L12))
write("glsl_in_pin_name.json", preset(const_node(), "[" + link(1, G, 2, "displacement") + "]"))
write("glsl_in_param_key.json", preset(const_node('{"' + G + '": 1}'), L12))
write("glsl_in_surface.json", preset(const_node(), L12, '"settings": {"surface": "' + G + '"}, '))

# --- GLSL-looking text where it is allowed: valid presets (strings/); the text must not reach GLSL
def string_preset(name, nodes, links, extra=""):
    write(os.path.join("strings", name), preset(nodes, links, extra))
P = '[{"id": 1, "type": "parameter", "params": {"name": "%s"}}, ' + OUT + ']'
string_preset("param_name_comment_close.json", P % G, L12)
string_preset("param_name_version.json", P % "#version 100 // RELEVO_INJECTED }", L12)
string_preset("param_name_unicode.json", P % "RELEVO_INJECTED \u2215* \u2217/ }{ \u00e9", L12)
string_preset("image_path_glsl.json", '[{"id": 1, "type": "image_height", "params": {"path": "%s.png"}}, %s]' % (G, OUT), L12)
string_preset("description_glsl.json", const_node(), L12,
              '"description": "*/ }\\n#define RELEVO_INJECTED 1\\nvoid main() { discard; } /*", ')

# --- images, each referenced by an image_*.json preset
def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)
def png(width, height, bit_depth=8, color_type=0, rows=None, idat=None):
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, 0)
    if idat is None:
        channels = {0: 1, 2: 3, 4: 2, 6: 4}[color_type]
        raw = b"".join(b"\x00" + bytes((x * 37 + y * 11) % 256 for x in range(width * channels * (bit_depth // 8))) for y in range(height))
        idat = zlib.compress(raw)
    return b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + png_chunk(b"IDAT", idat) + png_chunk(b"IEND", b"")
good = png(8, 8)
write("images/zero_byte.png", b"")
write("images/truncated.png", good[: len(good) - 30])
write("images/json_named.png", full)
write("images/huge_dimensions.png", png(1000000, 1000000, idat=zlib.compress(b"\x00" * 64)))
write("images/huge_area.png", png(16384, 16384, 16, 6, idat=zlib.compress(b"\x00" * 4096)))
write("images/zero_width.png", png(0, 8, idat=zlib.compress(b"\x00" * 8)))
bad_crc = bytearray(good); bad_crc[good.index(b"IDAT") + 6] ^= 0xff
write("images/bad_idat.png", bytes(bad_crc))
write("images/header_only.png", good[:33])
def tiff(width, height, channels, truncate=None):
    pixels = bytes((i * 7) % 256 for i in range(width * height * channels))
    entries = [(256, 3, 1, width), (257, 3, 1, height), (258, 3, 1, 8), (259, 3, 1, 1), (262, 3, 1, 1),
               (273, 4, 1, 0), (277, 3, 1, channels), (278, 3, 1, height), (279, 4, 1, len(pixels)), (284, 3, 1, 1)]
    if channels > 1:
        entries.append((338, 3, 1, 0))  # ExtraSamples: unspecified (count simplified to 1)
    ifd_offset = 8
    data_offset = ifd_offset + 2 + 12 * len(entries) + 4
    out = b"II*\x00" + struct.pack("<I", ifd_offset) + struct.pack("<H", len(entries))
    for tag, typ, count, value in entries:
        if tag == 273: value = data_offset
        out += struct.pack("<HHI", tag, typ, count) + (struct.pack("<HH", value, 0) if typ == 3 else struct.pack("<I", value))
    out += struct.pack("<I", 0) + pixels
    return out[:truncate] if truncate else out
write("images/sixteen_channels.tif", tiff(4, 4, 16))
write("images/truncated.tif", tiff(64, 64, 1, truncate=200))
write("images/text_named.tif", "this is not a TIFF\n")
write("images/garbage.exr", b"\x76\x2f\x31\x01" + bytes((i * 131 + 7) % 256 for i in range(300)))
# --- formats: only PNG, JPEG, TIFF, OpenEXR and Radiance HDR, the reader chosen by the extension and the
# content's signature checked, before any other OpenImageIO plugin sees the path (docs/LIMITS.md)
write("images/png_named.tif", good)
write("images/tif_named.png", tiff(4, 4, 1))
write("images/jpeg_named.png", b"\xff\xd8\xff\xe0\x00\x10JFIF\x00\x01\x01\x00\x00\x01\x00\x01\x00\x00")
write("images/hdr_named.exr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 1\n\x80\x80\x80\x80")
write("images/png_named.hdr", good)
write("images/png_without_extension", good)
write("images/dicom.dcm", b"\x00" * 128 + b"DICM" + b"\x02\x00\x00\x00UL\x04\x00\x00\x00\x00\x00")
write("images/movie.mp4", struct.pack(">I", 24) + b"ftypisom\x00\x00\x02\x00isomiso2")
write("images/photo.heic", struct.pack(">I", 24) + b"ftypheic\x00\x00\x00\x00mif1heic")
write("images/volume.vdb", b"\x20\x42\x44\x56" + bytes(12))
write("images/camera.raw", bytes(64))
write("images/generated.nul", b"")  # OpenImageIO's null reader makes pixels of any size from nothing
# --- the budget of one material: 1 GiB decoded over its distinct files, checked on the headers. Each of
# these claims 16384² grey (1 GiB as float) in a few bytes; its pixels never decode (the IDAT is short).
big = png(16384, 16384, idat=zlib.compress(b"\x00" * 4096))
write("images/budget_a.png", big)
write("images/budget_b.png", big)
write("image_budget_two_files.json", preset(
    '[{"id": 1, "type": "image_height", "params": {"path": "images/budget_a.png"}}, '
    '{"id": 3, "type": "image_height", "params": {"path": "images/budget_b.png"}}, {"id": 4, "type": "add"}, ' + OUT + ']',
    "[" + ", ".join([link(1, "out", 4, "a"), link(3, "out", 4, "b"), link(4, "out", 2, "displacement")]) + "]"))
for image in sorted(f for f in os.listdir(os.path.join(here, "images")) if os.path.isfile(os.path.join(here, "images", f))):
    stem = os.path.splitext(image)[0] + "_" + os.path.splitext(image)[1][1:]
    write("image_" + stem + ".json", preset(
        '[{"id": 1, "type": "image_height", "params": {"path": "images/%s"}}, %s]' % (image, OUT), L12))
write("image_missing_file.json", preset(
    '[{"id": 1, "type": "image_height", "params": {"path": "images/does_not_exist.png"}}, ' + OUT + ']', L12))
write("image_path_is_folder.json", preset(
    '[{"id": 1, "type": "image_height", "params": {"path": "images"}}, ' + OUT + ']', L12))

# --- bakes that give NaN or ±inf (bake/): valid presets, so `relevo bake` and `relevo render` must succeed
# with a warning and a finite height range. On the plane, x = 2 (u − ½); the 16² bake's texel centre
# u = 8.5 / 16 has x = 0.0625 exactly, so x − 0.0625 is 0 there: 0 / 0 is NaN, 1 / 0 is +inf.
os.makedirs(os.path.join(here, "bake"), exist_ok=True)
def zero_column(divide_links):
    return preset('[{"id": 1, "type": "position"}, {"id": 3, "type": "split"}, '
                  '{"id": 4, "type": "constant", "params": {"value": 0.0625}}, {"id": 5, "type": "subtract"}, '
                  '{"id": 6, "type": "constant", "params": {"value": 1.0}}, {"id": 7, "type": "divide"}, ' + OUT + ']',
                  "[" + ", ".join([link(1, "out", 3, "v"), link(3, "x", 5, "a"), link(4, "out", 5, "b")] + divide_links +
                                  [link(7, "out", 2, "displacement")]) + "]",
                  '"settings": {"surface": "plane", "heightScale": 0.2}, ')
write("bake/nan_divide.json", zero_column([link(5, "out", 7, "a"), link(5, "out", 7, "b")]))
write("bake/inf_divide.json", zero_column([link(6, "out", 7, "a"), link(5, "out", 7, "b")]))

# --- graph cost (core/graph_cost.h): valid graphs too costly to draw, refused by validate
def summed(count, node, extra=""):
    nodes, links, total = [], [], None
    for i in range(count):
        nid = i + 1
        nodes.append('{"id": %d, %s}' % (nid, node))
        if total is None:
            total = nid
            continue
        add = count + i
        nodes.append('{"id": %d, "type": "add"}' % add)
        links += [link(total, "out", add, "a"), link(nid, "out", add, "b")]
        total = add
    out = 2 * count
    nodes.append('{"id": %d, "type": "output"}' % out)
    links.append(link(total, "out", out, "displacement"))
    return preset("[" + ", ".join(nodes) + "]", "[" + ", ".join(links) + "]", extra)
FBM16 = '"type": "fbm", "params": {"octaves": 16}'
write("cost_fbm16_x256.json", summed(256, FBM16))    # 4096 noise evaluations per sample
write("cost_fbm16_x1023.json", summed(1023, FBM16))  # 16368, 2046 nodes
write("cost_ridged_max_x64.json", summed(64, '"type": "ridged_multifractal", "params": {"octaves": 16, "frequency": 1000, "lacunarity": 8}', ))
chain = ['{"id": 1, "type": "transform", "params": {"scale": [1.0001, 1, 1]}}']
chain_links = []
for i in range(2, 2047):
    chain.append('{"id": %d, "type": "transform", "params": {"scale": [1.0001, 1, 1]}}' % i)
    chain_links.append(link(i - 1, "out", i, "p"))
chain += ['{"id": 2047, "type": "noise"}', '{"id": 2048, "type": "output"}']
chain_links += [link(2046, "out", 2047, "p"), link(2047, "out", 2048, "displacement")]
write("cost_transform_x2046.json", preset("[" + ", ".join(chain) + "]", "[" + ", ".join(chain_links) + "]"))

# Every format refusal in one material: each image node's error printed, located at its own node.
FORMAT_REFUSALS = ["png_named.tif", "tif_named.png", "jpeg_named.png", "hdr_named.exr", "png_named.hdr", "png_without_extension",
                   "dicom.dcm", "movie.mp4", "photo.heic", "volume.vdb", "camera.raw", "generated.nul"]
write("image_every_format_refusal.json", preset(
    "[" + ", ".join('{"id": %d, "type": "image_height", "params": {"path": "images/%s"}}' % (10 + i, f)
                    for i, f in enumerate(FORMAT_REFUSALS)) + ", " + OUT + "]", "[" + link(10, "out", 2, "displacement") + "]"))

# Valid seeds for the image fuzz target (not hostile): tests/fuzz/seeds/image/
seeds = os.path.join(here, "..", "fuzz", "seeds", "image")
os.makedirs(seeds, exist_ok=True)
for name, data in [("gray8.png", png(8, 8)), ("rgba16.png", png(4, 4, 16, 6)), ("rgb8.png", png(5, 3, 8, 2)),
                   ("gray.tif", tiff(4, 4, 1)), ("two_channel.tif", tiff(3, 3, 2))]:
    with open(os.path.join(seeds, name), "wb") as f:
        f.write(data)
