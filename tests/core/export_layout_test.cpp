// core/export_layout on small hand-written stages: one location per uniform name across stages,
// matrices counted by their columns, existing layouts kept, stage interfaces matched by name, the
// Vulkan block the same in every stage, and clear Internal errors for what the pass cannot handle.
#include "core/export_layout.h"

#include <gtest/gtest.h>

#include <regex>

namespace relevo {
namespace {

const char* const kVertex = R"(#version 450 core
uniform mat4 u_model;  // object → world
uniform float u_b, u_a;
/* uniform float u_commented; */
layout(binding = 3) uniform usampler2D u_table;
uniform sampler2D u_image;
out vec2 vUv;
flat out int vInstance;
out vec3 vColor[2];
float helper(in float x, out float y) { y = x; return x; }
void main() {
    vInstance = gl_InstanceID;
    vUv = vec2(gl_VertexID) * u_a + u_b;
    vColor[0] = vColor[1] = vec3(u_model[0][0]);
}
)";

const char* const kFragment = R"(#version 450 core
uniform float u_a;
uniform vec3 u_light;
uniform mat3 u_normalMatrix;
layout(binding = 3) uniform usampler2D u_table;
in vec3 vColor[2];
in vec2 vUv;
flat in int vInstance;
out vec4 fragColor;
void main() { fragColor = vec4(u_normalMatrix * u_light * u_a + vColor[1], float(vInstance) + vUv.x); }
)";

// The location a declaration of name got in text ("layout(... location = N ...) ... name"), or -1.
int locationOf(const std::string& text, const std::string& name) {
    const std::regex declaration("layout\\(([^)]*)\\)[^;]*\\b" + name + "\\b[^;]*;");
    std::smatch m;
    if (!std::regex_search(text, m, declaration)) return -1;
    std::smatch value;
    const std::string inner = m[1].str();
    if (!std::regex_search(inner, value, std::regex("location = (\\d+)"))) return -1;
    return std::stoi(value[1].str());
}

StageSources pair() {
    StageSources s;
    s.vertex = kVertex;
    s.fragment = kFragment;
    return s;
}

TEST(ExportLayout, OpenGlLocationsAreOnePerNameAndCountMatrixColumns) {
    auto laidOut = layOutProgram(pair(), LayoutFlavour::OpenGl, {{"u_image", 5}});
    ASSERT_TRUE(laidOut.ok()) << laidOut.error().message;
    std::map<std::string, LaidOutUniform> byName;
    for (const LaidOutUniform& u : laidOut->uniforms) byName[u.name] = u;
    ASSERT_EQ(byName.size(), 5u);  // u_a, u_b, u_light, u_model, u_normalMatrix; not the commented one
    // By name in byte order, consecutive, a matrix taking one location per column.
    EXPECT_EQ(byName["u_a"].location, 0);
    EXPECT_EQ(byName["u_b"].location, 1);
    EXPECT_EQ(byName["u_light"].location, 2);
    EXPECT_EQ(byName["u_model"].location, 3);
    EXPECT_EQ(byName["u_normalMatrix"].location, 7);  // after u_model's 4
    // u_a is declared in both stages: the same location in both texts.
    EXPECT_EQ(locationOf(laidOut->stages.vertex, "u_a"), 0);
    EXPECT_EQ(locationOf(laidOut->stages.fragment, "u_a"), 0);
    // `uniform float u_b, u_a;` is split into one declaration per name.
    EXPECT_NE(laidOut->stages.vertex.find("layout(location = 1) uniform float u_b; layout(location = 0) uniform float u_a;"), std::string::npos)
        << laidOut->stages.vertex;
    EXPECT_NE(laidOut->stages.vertex.find("/* uniform float u_commented; */"), std::string::npos);
    EXPECT_NE(laidOut->stages.vertex.find("layout(location = 3) uniform mat4 u_model;  // object → world"), std::string::npos);
}

TEST(ExportLayout, OpenGlKeepsExistingBindingsAndMatchesInterfacesByName) {
    auto laidOut = layOutProgram(pair(), LayoutFlavour::OpenGl, {{"u_image", 5}});
    ASSERT_TRUE(laidOut.ok()) << laidOut.error().message;
    const std::string& v = laidOut->stages.vertex;
    const std::string& f = laidOut->stages.fragment;
    EXPECT_NE(v.find("layout(binding = 3) uniform usampler2D u_table;"), std::string::npos) << v;  // kept, nothing added
    EXPECT_NE(v.find("layout(binding = 5) uniform sampler2D u_image;"), std::string::npos) << v;   // the unit given
    ASSERT_EQ(laidOut->samplers.size(), 2u);
    EXPECT_EQ(laidOut->samplers[0].name, "u_table");
    EXPECT_EQ(laidOut->samplers[0].binding, 3);
    // vColor (2 locations), vInstance, vUv by name: 0-1, 2, 3 on both sides of the interface.
    for (const auto& [name, location] : {std::pair{"vColor", 0}, std::pair{"vInstance", 2}, std::pair{"vUv", 3}}) {
        EXPECT_EQ(locationOf(v, name), location) << name;
        EXPECT_EQ(locationOf(f, name), location) << name;
    }
    EXPECT_EQ(locationOf(f, "fragColor"), 0);
    // Function parameters are no stage outputs; the body is untouched.
    EXPECT_NE(v.find("float helper(in float x, out float y)"), std::string::npos);
    EXPECT_NE(v.find("gl_VertexID"), std::string::npos);
}

TEST(ExportLayout, OpenGlHonoursALocationAlreadyGiven) {
    StageSources s = pair();
    s.fragment.replace(s.fragment.find("uniform vec3 u_light;"), 21, "layout(location = 0) uniform vec3 u_light;");
    auto laidOut = layOutProgram(s, LayoutFlavour::OpenGl, {});
    ASSERT_TRUE(laidOut.ok()) << laidOut.error().message;
    std::map<std::string, int> location;
    for (const LaidOutUniform& u : laidOut->uniforms) location[u.name] = u.location;
    EXPECT_EQ(location["u_light"], 0);
    EXPECT_EQ(location["u_a"], 1);  // the lowest free
    EXPECT_NE(laidOut->stages.fragment.find("layout(location = 0) uniform vec3 u_light;"), std::string::npos);
    EXPECT_EQ(laidOut->samplers.front().binding, 0);  // u_image without a unit: the lowest free binding
}

TEST(ExportLayout, VulkanHasOneBlockWithTheSameMembersInEveryStage) {
    auto laidOut = layOutProgram(pair(), LayoutFlavour::Vulkan, {{"u_image", 5}});
    ASSERT_TRUE(laidOut.ok()) << laidOut.error().message;
    const std::string& v = laidOut->stages.vertex;
    const std::string& f = laidOut->stages.fragment;
    const std::size_t vBlock = v.find("layout(std140, set = 0, binding = 0) uniform RelevoUniforms {");
    const std::size_t fBlock = f.find("layout(std140, set = 0, binding = 0) uniform RelevoUniforms {");
    ASSERT_NE(vBlock, std::string::npos) << v;
    ASSERT_NE(fBlock, std::string::npos) << f;
    EXPECT_EQ(v.substr(vBlock, v.find("};", vBlock) - vBlock), f.substr(fBlock, f.find("};", fBlock) - fBlock));
    // Largest alignment first, then by name; std140 offsets.
    std::vector<std::pair<std::string, int>> members;
    for (const LaidOutUniform& u : laidOut->uniforms) members.emplace_back(u.name, u.offset);
    const std::vector<std::pair<std::string, int>> expected{{"u_light", 0}, {"u_model", 16}, {"u_normalMatrix", 80}, {"u_a", 128}, {"u_b", 132}};
    EXPECT_EQ(members, expected);
    EXPECT_EQ(laidOut->blockSize, 144);
    // No loose uniform is left; samplers get set 1; the vertex and instance numbers Vulkan's names.
    EXPECT_EQ(v.find("\nuniform "), std::string::npos) << v;
    EXPECT_NE(v.find("layout(binding = 3, set = 1) uniform usampler2D u_table;"), std::string::npos) << v;
    EXPECT_NE(v.find("layout(set = 1, binding = 5) uniform sampler2D u_image;"), std::string::npos) << v;
    EXPECT_NE(v.find("vInstance = gl_InstanceIndex;"), std::string::npos);
    EXPECT_NE(v.find("vec2(gl_VertexIndex)"), std::string::npos);
    EXPECT_EQ(locationOf(f, "vUv"), 3);
}

TEST(ExportLayout, TessellationPerVertexArraysAndPatchVariables) {
    StageSources s;
    s.vertex = "#version 450 core\nout vec2 vUv;\nvoid main() { vUv = vec2(0.0); }\n";
    s.tessControl = "#version 450 core\nlayout(vertices = 4) out;\nin vec2 vUv[];\nout vec2 cUv[];\npatch out vec4 tcRect;\n"
                    "void main() { cUv[gl_InvocationID] = vUv[gl_InvocationID]; tcRect = vec4(0.0); }\n";
    s.tessEvaluation = "#version 450 core\nlayout(quads, equal_spacing, ccw) in;\nin vec2 cUv[];\npatch in vec4 tcRect;\nout vec2 teUv;\n"
                       "void main() { teUv = cUv[0] + tcRect.xy; gl_Position = vec4(0.0); }\n";
    s.fragment = "#version 450 core\nin vec2 teUv;\nout vec4 color;\nvoid main() { color = vec4(teUv, 0.0, 1.0); }\n";
    auto laidOut = layOutProgram(s, LayoutFlavour::OpenGl, {});
    ASSERT_TRUE(laidOut.ok()) << laidOut.error().message;
    EXPECT_NE(laidOut->stages.tessControl.find("layout(vertices = 4) out;"), std::string::npos);
    EXPECT_NE(laidOut->stages.tessControl.find("layout(location = 0) out vec2 cUv[];"), std::string::npos);
    EXPECT_NE(laidOut->stages.tessControl.find("layout(location = 1) patch out vec4 tcRect;"), std::string::npos);
    EXPECT_NE(laidOut->stages.tessEvaluation.find("layout(location = 1) patch in vec4 tcRect;"), std::string::npos);
    EXPECT_NE(laidOut->stages.tessEvaluation.find("layout(quads, equal_spacing, ccw) in;"), std::string::npos);
}

TEST(ExportLayout, WhatThePassCannotHandleIsAnInternalError) {
    const std::pair<const char*, const char*> cases[] = {
        {"uniform Block { float x; };", "interface block"},
        {"uniform float u_a[N];", "not an integer literal"},
        {"uniform vec2 u_a;", "another type"},  // u_a is a float in the fragment stage
        {"uniform Light u_l;", "does not know"},
    };
    for (const auto& [text, why] : cases) {
        StageSources s = pair();
        s.vertex.insert(s.vertex.find('\n') + 1, std::string(text) + "\n");
        auto laidOut = layOutProgram(s, LayoutFlavour::OpenGl, {});
        ASSERT_FALSE(laidOut.ok()) << text;
        EXPECT_EQ(laidOut.error().code, ErrorCode::Internal) << text;
        EXPECT_NE(laidOut.error().message.find(why), std::string::npos) << text << ": " << laidOut.error().message;
    }
    StageSources open = pair();
    open.fragment += "/* never closed\n";
    auto unterminated = layOutProgram(open, LayoutFlavour::OpenGl, {});
    ASSERT_FALSE(unterminated.ok());
    EXPECT_NE(unterminated.error().message.find("fragment stage"), std::string::npos) << unterminated.error().message;
    EXPECT_NE(unterminated.error().message.find("unterminated"), std::string::npos) << unterminated.error().message;
    StageSources s = pair();
    s.vertex.insert(s.vertex.find('\n') + 1, "uniform float u_init = 1.0;\n");
    EXPECT_TRUE(layOutProgram(s, LayoutFlavour::OpenGl, {}).ok());
    auto vulkan = layOutProgram(s, LayoutFlavour::Vulkan, {});
    ASSERT_FALSE(vulkan.ok());
    EXPECT_NE(vulkan.error().message.find("initializer"), std::string::npos) << vulkan.error().message;
}

}  // namespace
}  // namespace relevo
