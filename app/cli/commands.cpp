// The table of relevo commands and their help texts.
#include "app/cli/commands.h"

#include "app/bench/bench_cli.h"

namespace relevo::cli {

const std::vector<Command>& commands() {
    static const std::vector<Command> table{
        {"validate", "check a preset and print every diagnostic",
         "usage: relevo validate PRESET\n"
         "Loads PRESET, checks it against the node library and validates the graph (cycles, types,\n"
         "links, required inputs, output). Prints each diagnostic as FILE:POINTER: error|warning: message.\n"
         "Exit 0 when there are no errors, 1 when there are.\n",
         runValidate},
        {"eval", "print the displacement at points, from the CPU reference evaluator",
         "usage: relevo eval PRESET --at x,y,z [--uv u,v] [--normal x,y,z] [--gpu [--path P]]\n"
         "       relevo eval PRESET --points FILE [--gpu [--path P]]\n"
         "Evaluates the material's displacement in double precision at an object-space point (the\n"
         "undisplaced surface point). --points reads one 'x y z [u v]' per line ('#' starts a comment)\n"
         "and prints one value per line. The normal defaults to the position's direction.\n"
         "--gpu evaluates the generated GLSL on the GPU instead (float32), for cross-checks;\n"
         "--path interpreted: through the graph interpreter instead of the generated programs.\n",
         runEval},
        {"bounds", "print guaranteed bounds of the displacement over the surface",
         "usage: relevo bounds PRESET [--surface sphere|cylinder|torus|plane]\n"
         "Bounds the displacement h (before the height scale) over the whole surface (default: the\n"
         "preset's) by interval analysis of the graph: every CPU evaluation there lies within them.\n"
         "Prints the surface, the highest spatial frequency and the rate (a Lipschitz bound of h along\n"
         "the surface, per object unit), the height scale, and last 'hmin hmax' with 17 significant\n"
         "digits (inf where a division by a range holding 0 leaves h unbounded). The rules:\n"
         "docs/MATH.md, 'Interval analysis of a graph'.\n",
         runBounds},
        {"format", "rewrite a preset in canonical form",
         "usage: relevo format PRESET [-o OUT] [--force]\n"
         "Loads PRESET and saves it (atomically) in the canonical form the editor writes: fixed key\n"
         "order, every parameter spelled out. Without -o the file is replaced. Graph problems are kept.\n"
         "--force: replace an output that is a symbolic link (the link itself), a FIFO or a read-only file;\n"
         "without it they are refused (exit 1). Folders and devices are always refused.\n",
         runFormat},
        {"nodes", "list the node library (types, pins, parameters)",
         "usage: relevo nodes [--markdown]\n"
         "Prints every node type; --markdown prints the full reference (docs/NODES.md).\n",
         runNodes},
        {"render", "draw the tessellated and POM variants headless to an image",
         "usage: relevo render PRESET -o out.png [--variant tess|pom|both] [--size WxH] [--bake-size N]\n"
         "                     [--height-map FILE [--normal-map FILE]] [--mesh FILE] [--environment FILE|default\n"
         "                     [--environment-strength S] [--environment-rotation DEG]] [--path P] [--force] [drawing options]\n"
         "Renders through EGL without a window. both: the two variants side by side, one camera.\n"
         "--mesh FILE: a triangle mesh (.obj, .gltf, .glb; centred and fitted to the unit sphere) displaced\n"
         "instead of the surface (default: the preset's \"mesh\" setting, relative to its folder); POM draws\n"
         "only the parametric surfaces, so with a mesh the variant is tess.\n"
         "The POM height comes from a GPU bake of the graph over the uv domain (--bake-size, default 1024).\n"
         "--height-map: the thesis's precomputed-map mode; the image is the displacement, --normal-map its\n"
         "tangent-space normals. Prints the GPU time of each variant on stderr.\n"
         "--environment FILE: also light with an equirectangular .hdr/.exr environment map (z up; default: the\n"
         "shipped materials/environments/default.hdr); --environment-strength S scales it (default 1),\n"
         "--environment-rotation DEG turns it about z (counter-clockwise seen from above). Off without the\n"
         "flag: the thesis's directional light alone.\n"
         "--path specialised|interpreted: the programs generated for the graph (default), or the graph\n"
         "interpreter, compiled once for every graph (the same pixels; what the editor draws first).\n"
         "--force: replace an output that is a symbolic link (the link itself), a FIFO or a read-only file;\n"
         "without it they are refused (exit 1). Folders and devices are always refused.\n",
         runRender, true},
        {"bake", "bake 16-bit height and normal maps on the GPU",
         "usage: relevo bake PRESET -o height.png [--normal normal.png] [--size N] [--path P] [--force] [drawing options]\n"
         "Evaluates the material over the surface's uv domain (default 1024²). The height map holds\n"
         "(h − hmin) / (hmax − hmin); the range is printed. Normals are tangent space, n · ½ + ½.\n"
         "--force: replace an output that is a symbolic link (the link itself), a FIFO or a read-only file;\n"
         "without it they are refused (exit 1). Folders and devices are always refused.\n",
         runBake, true},
        {"export", "write the standalone shader set, baked maps and uniforms for other engines",
         "usage: relevo export PRESET -o DIR [--size WxH] [--bake-size N] [--target gl|vulkan|hlsl|msl|all]\n"
         "                     [--mesh FILE] [--line-directives] [--force] [--path specialised|interpreted] [drawing options]\n"
         "Writes the tessellated program (tessellated.vert/.tesc/.tese/.frag), the POM program (pom.*), the\n"
         "bake program (bake.*), the mesh program (mesh.*), material.glsl (the material's functions alone), the maps baked on the GPU\n"
         "(height.exr/.png, normal.exr/.png, N² texels, default 1024), copies of the images the graph reads\n"
         "(images/), uniforms.json (every uniform with its type and value, the parameters, the host's\n"
         "uniforms, the textures) and README.md (the draw recipe). The GLSL declares every location and\n"
         "binding (it passes glslangValidator -G). --size WxH: the viewport the host matrices are for\n"
         "(default 800x600, relevo render's for one program); the framing is relevo render's.\n"
         "--target adds, beside the GLSL: vulkan: vulkan/*.{vert,tesc,tese,frag} (Vulkan GLSL), *.spv and\n"
         "layout.json (the uniform block's std140 offsets); hlsl: hlsl/*.hlsl (shader model 5.0; vertex and\n"
         "fragment stages); msl: msl/*.metal (MSL 2.1); all: every one. The default, gl, writes the GLSL alone.\n"
         "--mesh FILE (default: the preset's \"mesh\" setting): also write mesh.bin, the mesh as relevo render\n"
         "--mesh draws it (interleaved vertices, then indices), with the mesh program's bounds and framing for it.\n"
         "--line-directives: keep #line markers (driver errors then name Relevo's sources).\n"
         "Needs an OpenGL 4.5 context (it bakes); without one nothing is written (exit 1).\n"
         "All or nothing: written to a new folder beside DIR, renamed into place when complete. An existing\n"
         "DIR is replaced only when it holds nothing but an earlier export's files. --force: a DIR that is\n"
         "a symbolic link is replaced by the export (the link's target is untouched).\n",
         runExport, true},
        {"bench", kBenchSummary, kBenchUsage, runBench},
        {"edit", "open the node editor on a preset (the default material without one)",
         "usage: relevo edit [PRESET] [--script actions.json] [--screenshot out.png [--frames N]] [--save-to out.json]\n"
         "Opens a window with the node canvas, inspector, preview and diagnostics log; Help → Shortcuts\n"
         "lists the keys. The window layout is kept in $XDG_CONFIG_HOME/relevo (or ~/.config/relevo).\n"
         "--screenshot: render N frames (default 3; with --script, after it ends), save the window as PNG, exit.\n"
         "--script: play a JSON list of UI actions through the real UI, e.g.\n"
         "  [{\"action\": \"add_node\", \"type\": \"noise\", \"at\": [100, 200]},\n"
         "   {\"action\": \"link\", \"from\": [2, \"out\"], \"to\": [1, \"displacement\"]}, {\"action\": \"undo\"}]\n"
         "  A failing action prints FILE:/INDEX: error: ... and exits 1. tests/editor/README.md lists the actions.\n"
         "--save-to: save the preset there before exiting (with --script or --screenshot).\n",
         runEdit},
    };
    return table;
}

}  // namespace relevo::cli
