// The table of relevo commands and their help texts.
#include "app/cli/commands.h"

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
         "usage: relevo eval PRESET --at x,y,z [--uv u,v] [--normal x,y,z]\n"
         "       relevo eval PRESET --points FILE\n"
         "Evaluates the material's displacement in double precision at an object-space point (the\n"
         "undisplaced surface point). --points reads one 'x y z [u v]' per line ('#' starts a comment)\n"
         "and prints one value per line. The normal defaults to the position's direction.\n",
         runEval},
        {"format", "rewrite a preset in canonical form",
         "usage: relevo format PRESET [-o OUT]\n"
         "Loads PRESET and saves it (atomically) in the canonical form the editor writes: fixed key\n"
         "order, every parameter spelled out. Without -o the file is replaced. Graph problems are kept.\n",
         runFormat},
    };
    return table;
}

}  // namespace relevo::cli
