// README.md of an export: how a host draws each program, written from uniforms.json's own contents so
// the two cannot disagree.
#include <sstream>

#include "app/render/export_parts.h"

namespace relevo::export_detail {
namespace {

using Json = nlohmann::ordered_json;

std::string text(const Json& j) { return j.is_string() ? j.get<std::string>() : j.dump(); }

}  // namespace

std::string exportReadme(const Json& m) {
    std::ostringstream out;
    const Json& size = m["size"];
    out << "# " << text(m["source"]) << ", exported by Relevo\n\n"
        << "Everything an OpenGL 4.5 host needs to draw this material is in this folder: the programs' GLSL stages, "
        << "`material.glsl` (the material's functions alone, for your own shaders), the baked height and normal maps, "
        << "copies of the images the material reads (`images/`), and `uniforms.json`, which lists every uniform with its "
        << "type and value. This file is the recipe.\n\n"
        << "## Files\n\n";
    for (const Json& p : m["programs"]) {
        out << "- program `" << text(p["name"]) << "`:";
        for (const Json& f : p["files"]) out << " `" << text(f) << "`";
        out << "\n";
    }
    out << "- `material.glsl`: " << m["materialLibrary"]["functions"].size()
        << " functions (see its header); paste it after your own shader's version directive (GLSL 4.50).\n";
    if (m["maps"]["baked"].get<bool>())
        out << "- `height.exr` / `height.png`, `normal.exr` / `normal.png`: the maps baked at " << text(m["maps"]["size"][0])
            << "², height range " << text(m["maps"]["heightRange"]) << ".\n";
    else
        out << "- no baked maps: " << text(m["maps"]["note"]) << "\n";
    for (const Json& image : m["images"]) out << "- `" << text(image["file"]) << "`: read by node " << text(image["node"]) << ".\n";
    if (m.contains("mesh")) {
        const Json& mesh = m["mesh"];
        out << "- `mesh.bin`: the mesh " << text(mesh["source"]) << " for the `mesh` program, " << text(mesh["vertexCount"])
            << " vertices and " << text(mesh["triangleCount"]) << " triangles, " << text(mesh["byteOrder"]) << ": " << text(mesh["vertexCount"])
            << " interleaved vertices of " << text(mesh["vertexStride"]) << " bytes from byte 0, then " << text(mesh["indexCount"])
            << " indices (" << text(mesh["indexType"]) << ") from byte " << text(mesh["indexOffset"]) << "; positions "
            << text(mesh["positions"]) << ".\n";
    }
    out << "- `uniforms.json`: " << text(m["conventions"]["values"]) << ". Matrices: " << text(m["conventions"]["matrices"]) << ".\n\n";

    out << "## Conventions\n\n"
        << "- " << text(m["conventions"]["space"]) << ".\n"
        << "- " << text(m["conventions"]["clip"]) << ".\n"
        << "- The host uniforms (`host` in uniforms.json) are per frame: u_model (object to world), u_modelInverse, u_normalMatrix "
        << "(inverse transpose of u_model's 3x3), u_viewProjection (projection * view, world to clip), u_cameraWorld (eye), "
        << "u_viewportSize (pixels), u_patchCount, u_instanceBase, u_maxTessLevel (your GL_MAX_TESS_GEN_LEVEL). Their values in "
        << "uniforms.json are the camera `camera` at the aspect " << text(size[0]) << " / " << text(size[1])
        << " (export --size), which draw what `relevo render --size " << text(size[0]) << "x" << text(size[1]) << "` draws.\n"
        << "- Every texture: rows flipped on upload (an image file's first row is v = 1), linear filtering, no mipmaps, "
        << "GL_REPEAT (the noise table: nearest). Bind each on the unit `textures` gives; the samplers' uniforms hold those units. "
        << "The environment map's unit may stay empty: the programs sample it only where u_environment is 1, and it is 0 here.\n\n";

    out << "## Textures\n\n";
    for (const Json& t : m["textures"])
        out << "- unit " << text(t["unit"]) << ": `" << text(t["name"]) << "` (" << text(t["type"]) << "), " << text(t["bind"]) << "\n";
    if (m.contains("noiseTable"))
        out << "\nThe noise table: a GL_TEXTURE_2D of GL_RGBA8UI, 256 x 257, " << text(m["noiseTable"]["upload"])
            << " where data is `noiseTable.data` decoded from base64; nearest filtering.\n";
    out << "\n";

    for (const Json& p : m["programs"]) {
        const Json& d = p["draw"];
        out << "## Drawing `" << text(p["name"]) << "`\n\n"
            << "1. Compile and link the stages";
        for (const Json& f : p["files"]) out << " `" << text(f) << "`";
        out << " (one program).\n"
            << "2. Set every uniform of `programs[name=" << text(p["name"]) << "].uniforms` (the host ones from your frame).\n"
            << "3. Bind the textures above.\n"
            << "4. Target: " << text(d["target"]) << ".";
        if (d.contains("clearColor")) out << " Clear colour " << text(d["clearColor"]) << ", depth " << text(d["clearDepth"]) << ".";
        out << "\n5. State: depth test " << text(d["depthTest"]);
        if (d.contains("depthWrite")) out << " with depth writes";
        out << ", face culling off, blending off.\n"
            << "6. Vertex input: ";
        if (d["vertexInput"].is_object()) {  // the mesh program's attributes
            out << "one vertex array object with these attributes (GL_FLOAT) and an element buffer of "
                << text(d["vertexInput"]["indices"]) << ":\n";
            for (const Json& a : d["vertexInput"]["attributes"])
                out << "   - location " << text(a["location"]) << ": `" << text(a["type"]) << " " << text(a["name"]) << "`, "
                    << text(a["meaning"]) << "\n";
            if (m.contains("mesh")) {
                out << "   From `mesh.bin`: one vertex buffer binding of stride " << text(m["mesh"]["vertexStride"]) << " bytes, the attributes at byte offsets";
                for (const Json& a : m["mesh"]["attributes"]) out << " " << text(a["offset"]) << " (" << text(a["name"]) << ")";
                out << "; the element buffer from byte " << text(m["mesh"]["indexOffset"]) << ".\n";
            }
            out << "  ";
        } else {
            out << text(d["vertexInput"]) << ".";
        }
        if (d.contains("patchVertices")) out << " `glPatchParameteri(GL_PATCH_VERTICES, " << text(d["patchVertices"]) << ")`.";
        out << "\n7. Draw: `" << text(d["call"]) << "`.\n";
        if (d.contains("output")) out << "8. Output: " << text(d["output"]) << ".\n";
        if (d.contains("note")) out << "\nNote: " << text(d["note"]) << ".\n";
        out << "\n";
    }

    out << "## Bake, then POM\n\n"
        << "The POM program reads the height from a texture: the baked map shipped here (`maps` in uniforms.json), or one "
        << "you bake yourself:\n\n"
        << "1. Draw the `bake` program into an N x N GL_RGBA32F target (u_bakeSize = (N, N)).\n"
        << "2. Read R back (glGetTexImage, GL_RED, GL_FLOAT): the height h per texel; hmin, hmax = its minimum and maximum "
        << "(skip non-finite texels).\n"
        << "3. Normalise: (h - hmin) / (hmax - hmin) (0 where hmax = hmin), into a GL_R32F (or GL_R16) texture, linear, repeat; "
        << "bind it on u_heightTexture's unit.\n"
        << "4. Pack the normal map: GBA * 0.5 + 0.5 into an RGB texture on u_normalMap's unit.\n"
        << "5. Set u_heightRange = (hmin, hmax) in the POM program.\n\n"
        << "The bake target's texel (x, y) is uv ((x + 0.5) / N, (y + 0.5) / N), so used directly as a texture it needs no "
        << "row flip; the files here do (their first row is v = 1).\n";
    return out.str();
}

}  // namespace relevo::export_detail
