// Test shader loading and the quad patch pipeline.
#include "gl_test_support.h"

#include <fstream>
#include <memory>
#include <sstream>

namespace relevo::gl::test {

std::string readShader(const std::string& name) {
    const std::string path = std::string(RELEVO_GL_TEST_DATA) + "/" + name;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        ADD_FAILURE() << "cannot read test shader " << path;
        return {};
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

ProgramSources quadPatchSources() {
    ProgramSources s;
    s.vertex = readShader("patch.vert");
    s.tessControl = readShader("quad.tesc");
    s.tessEvaluation = readShader("quad.tese");
    s.fragment = readShader("tesscoord.frag");
    return s;
}

}  // namespace relevo::gl::test
