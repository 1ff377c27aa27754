#!/usr/bin/env python3
"""Writes the hostile meshes of tests/hostile/meshes/ (deterministic, standard library only); the
expected refusal of each is in tests/mesh/mesh_hostile_test.cpp. Run: python3 make_hostile_meshes.py
(writes next to this script; truncated.glb is cut from materials/meshes/rock.glb)."""
import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def write(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


# A triangle: 3 positions, 3 uvs, 3 16-bit indices (+ 2 bytes padding) = 36 + 24 + 8 = 68 bytes.
def triangle_buffer(indices=(0, 1, 2)):
    b = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<6f", 0, 0, 1, 0, 0, 1)
    return b + struct.pack("<3H", *indices) + b"\0\0"


def gltf(buffer=None, uri=None, byte_length=None, primitive=None, accessors=None, views=None, extra=None, nodes=None):
    buffer = triangle_buffer() if buffer is None else buffer
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": nodes or [{"mesh": 0}],
        "meshes": [{"primitives": [primitive or {"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2}]}],
        "accessors": accessors or [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
            {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
        "bufferViews": views or [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 24},
            {"buffer": 0, "byteOffset": 60, "byteLength": 6},
        ],
        "buffers": [{"byteLength": len(buffer) if byte_length is None else byte_length,
                     "uri": uri or "data:application/octet-stream;base64," + base64.b64encode(buffer).decode()}],
    }
    if extra:
        doc.update(extra)
    return json.dumps(doc, indent=1, sort_keys=True) + "\n"


TRIANGLE_OBJ = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"

# OBJ
write("nan_vertex.obj", "# a NaN coordinate on line 3\nv 0 0 0\nv nan 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n")
write("index_out_of_range.obj", TRIANGLE_OBJ + "f 1/1 2/2 3/3\nf 1/1 3/3 9/2\n")  # line 8 refers to v 9
write("no_uvs.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
write("truncated.obj", TRIANGLE_OBJ + "f 1/1 2/2 3/")  # cut in the middle of line 7
write("huge_polygon.obj", TRIANGLE_OBJ + "f" + " 1/1" * 300 + "\n")
write("free_form.obj", TRIANGLE_OBJ + "cstype bspline\nf 1/1 2/2 3/3\n")

# glTF
write("huge_triangles_tiny_buffer.gltf", gltf(  # 10^8 triangles declared, a 12-byte buffer
    buffer=b"\0" * 12,
    accessors=[{"bufferView": 0, "componentType": 5126, "count": 1, "type": "VEC3"},
               {"bufferView": 0, "componentType": 5126, "count": 1, "type": "VEC2"},
               {"bufferView": 0, "componentType": 5125, "count": 300000000, "type": "SCALAR"}],
    views=[{"buffer": 0, "byteOffset": 0, "byteLength": 12}]))
write("million_triangles_tiny_buffer.gltf", gltf(  # under the limit, but the bytes are not there
    buffer=b"\0" * 12,
    accessors=[{"bufferView": 0, "componentType": 5126, "count": 1, "type": "VEC3"},
               {"bufferView": 0, "componentType": 5126, "count": 1, "type": "VEC2"},
               {"bufferView": 0, "componentType": 5125, "count": 3000000, "type": "SCALAR"}],
    views=[{"buffer": 0, "byteOffset": 0, "byteLength": 12}]))
write("index_out_of_range.gltf", gltf(buffer=triangle_buffer((0, 1, 7))))
write("nan_vertex.gltf", gltf(buffer=struct.pack("<9f", 0, 0, 0, float("nan"), 0, 0, 0, 1, 0) + triangle_buffer()[36:]))
write("no_uvs.gltf", gltf(primitive={"attributes": {"POSITION": 0}, "indices": 2}))
write("lines.gltf", gltf(primitive={"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "mode": 1}))
write("view_past_buffer.gltf", gltf(views=[{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                                           {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                                           {"buffer": 0, "byteOffset": 60, "byteLength": 600}]))
write("escape_buffer.gltf", gltf(uri="../secret.bin", byte_length=68))
write("escape_buffer_encoded.gltf", gltf(uri="sub/%2e%2e/%2E%2E/secret.bin", byte_length=68))
write("absolute_buffer.gltf", gltf(uri="/etc/passwd", byte_length=68))
write("url_buffer.gltf", gltf(uri="https://example.com/mesh.bin", byte_length=68))
write("missing_buffer.gltf", gltf(uri="not_here.bin", byte_length=68))
write("huge_byte_length.gltf", gltf(uri="not_here.bin", byte_length=10 ** 12))
write("node_cycle.gltf", gltf(nodes=[{"mesh": 0, "children": [1]}, {"children": [0]}]))
write("draco.gltf", gltf(extra={"extensionsRequired": ["KHR_draco_mesh_compression"],
                                "extensionsUsed": ["KHR_draco_mesh_compression"]}))
write("deep_json.gltf", gltf()[:-2] + ',"extras":' + "[" * 100 + "]" * 100 + "}\n")
write("bad_syntax.gltf", gltf().replace('"scene": 0,', '"scene": 0,,', 1))
with open(os.path.join(HERE, "..", "..", "..", "materials", "meshes", "rock.glb"), "rb") as f:
    rock = f.read()
write("truncated.glb", rock[: len(rock) // 2])
