// An independent host of a Relevo export: an OpenGL 4.5 program that uses ONLY the files of an export
// folder (uniforms.json, the GLSL stages, the baked maps, the images) and follows its README.md, with
// no Relevo code at all. It draws one program and writes what it drew as a PNG, so a test can compare
// it with `relevo render` at the same size.
//
//   export_host DIR PROGRAM OUT.png [--height exr|png]
//
// PROGRAM is tessellated, pom, or mesh (an export made with --mesh: mesh.bin). Exit 0 when drawn; 1 with a message on stderr otherwise.
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Json = nlohmann::json;

[[noreturn]] void fail(const std::string& why) { throw std::runtime_error(why); }

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail("cannot read " + path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// A surfaceless EGL context of desktop OpenGL 4.5 core (Mesa's surfaceless platform, else the default display).
void makeContext() {
    EGLDisplay display = EGL_NO_DISPLAY;
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless"))
        display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr)) fail("no EGL display");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API) failed");
    EGLConfig config = nullptr;
    EGLint count = 0;
    const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    if (!eglChooseConfig(display, configAttribs, &config, 1, &count) || count < 1) config = nullptr;
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
    if (context == EGL_NO_CONTEXT) fail("cannot create an OpenGL 4.5 core context");
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) fail("eglMakeCurrent failed");
}

GLenum stageOf(const std::string& file) {
    const std::string ext = file.substr(file.rfind('.'));
    if (ext == ".vert") return GL_VERTEX_SHADER;
    if (ext == ".tesc") return GL_TESS_CONTROL_SHADER;
    if (ext == ".tese") return GL_TESS_EVALUATION_SHADER;
    if (ext == ".frag") return GL_FRAGMENT_SHADER;
    fail("unknown stage " + file);
}

GLuint compileProgram(const std::string& dir, const Json& files) {
    const GLuint program = glCreateProgram();
    for (const Json& f : files) {
        const std::string file = f.get<std::string>();
        const std::string text = readText(dir + "/" + file);
        const GLuint shader = glCreateShader(stageOf(file));
        const char* source = text.c_str();
        glShaderSource(shader, 1, &source, nullptr);
        glCompileShader(shader);
        GLint ok = 0;
        glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            char log[4096] = {};
            glGetShaderInfoLog(shader, sizeof log, nullptr, log);
            fail(file + " does not compile: " + log);
        }
        glAttachShader(program, shader);
    }
    glLinkProgram(program);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        fail(std::string("link: ") + log);
    }
    return program;
}

// Sets one uniform from its uniforms.json entry (type and value as the conventions say).
void setUniform(GLuint program, const Json& u) {
    const std::string name = u.at("name"), type = u.at("type");
    const GLint at = glGetUniformLocation(program, name.c_str());
    if (at < 0) return;  // declared but unused in this program
    const Json& v = u.at("value");
    auto floats = [&] {
        std::vector<float> f;
        if (v.is_array())
            for (const Json& x : v) f.push_back(x.get<float>());
        else
            f.push_back(v.get<float>());
        return f;
    };
    if (type == "float") glProgramUniform1f(program, at, v.get<float>());
    else if (type == "int" || type.find("sampler") != std::string::npos) glProgramUniform1i(program, at, v.get<int>());
    else if (type == "bool") glProgramUniform1i(program, at, v.get<bool>() ? 1 : 0);
    else if (type == "ivec2") glProgramUniform2i(program, at, v[0].get<int>(), v[1].get<int>());
    else if (type == "vec2") glProgramUniform2fv(program, at, 1, floats().data());
    else if (type == "vec3") glProgramUniform3fv(program, at, 1, floats().data());
    else if (type == "vec4") glProgramUniform4fv(program, at, 1, floats().data());
    else if (type == "mat3") glProgramUniformMatrix3fv(program, at, 1, GL_FALSE, floats().data());
    else if (type == "mat4") glProgramUniformMatrix4fv(program, at, 1, GL_FALSE, floats().data());
    else fail("unknown uniform type " + type + " of " + name);
}

struct Pixels {
    int width = 0, height = 0, channels = 0;
    std::vector<float> data;  // top row first, as the file stores it
};

Pixels readImage(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) fail("cannot open " + path + ": " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    Pixels p{spec.width, spec.height, spec.nchannels, {}};
    p.data.resize(static_cast<std::size_t>(p.width) * p.height * p.channels);
    if (!in->read_image(0, 0, 0, p.channels, OIIO::TypeDesc::FLOAT, p.data.data())) fail("cannot read " + path);
    return p;
}

// A texture as uniforms.json describes: rows flipped (the file's first row is v = 1), linear, repeat.
GLuint uploadImage(const Pixels& p, GLenum internalFormat, bool repeatLastChannel) {
    static const GLenum kFormat[4] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
    GLuint t = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &t);
    glTextureStorage2D(t, 1, internalFormat, p.width, p.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const std::size_t row = static_cast<std::size_t>(p.width) * p.channels;
    for (int y = 0; y < p.height; ++y)
        glTextureSubImage2D(t, 0, 0, p.height - 1 - y, p.width, 1, kFormat[p.channels - 1], GL_FLOAT, p.data.data() + row * y);
    if (repeatLastChannel) {
        const GLint channel[4] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA};
        GLint swizzle[4];
        for (int c = 0; c < 4; ++c) swizzle[c] = channel[std::min(c, p.channels - 1)];
        glTextureParameteriv(t, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    }
    glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(t, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(t, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return t;
}

GLenum internalFormatNamed(const std::string& name) {
    if (name == "GL_R32F") return GL_R32F;
    if (name == "GL_RG32F") return GL_RG32F;
    if (name == "GL_RGB32F") return GL_RGB32F;
    if (name == "GL_RGBA32F") return GL_RGBA32F;
    if (name == "GL_R16") return GL_R16;
    if (name == "GL_RGB16") return GL_RGB16;
    fail("unknown internal format " + name);
}

std::vector<std::uint8_t> decodeBase64(const std::string& text) {
    const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::vector<std::uint8_t> out;
    std::uint32_t bits = 0;
    int count = 0;
    for (char c : text) {
        const std::size_t d = digits.find(c);
        if (d == std::string::npos) continue;
        bits = bits << 6 | static_cast<std::uint32_t>(d);
        if ((count += 6) >= 8) out.push_back(static_cast<std::uint8_t>(bits >> (count -= 8) & 255));
    }
    return out;
}

// Every texture of `textures`, on its unit.
void bindTextures(const std::string& dir, const Json& doc, const std::string& heightFormat) {
    const Json& maps = doc.at("maps");
    for (const char* map : {"height", "normal"}) {
        if (!maps.at("baked").get<bool>()) break;
        const Json& m = maps.at(map);
        for (const Json& f : m.at("files")) {
            const std::string file = f.at("file");
            if (file.substr(file.rfind('.') + 1) != heightFormat) continue;
            const GLuint t = uploadImage(readImage(dir + "/" + file), internalFormatNamed(f.at("internalFormat")), false);
            glBindTextureUnit(m.at("unit").get<GLuint>(), t);
        }
    }
    for (const Json& image : doc.at("images")) {
        const GLuint t = uploadImage(readImage(dir + "/" + image.at("file").get<std::string>()),
                                     internalFormatNamed(image.at("internalFormat")), true);
        glBindTextureUnit(image.at("unit").get<GLuint>(), t);
    }
    if (doc.contains("noiseTable")) {
        const Json& n = doc["noiseTable"];
        const std::vector<std::uint8_t> texels = decodeBase64(n.at("data"));
        const int w = n.at("size")[0], h = n.at("size")[1];
        if (texels.size() != static_cast<std::size_t>(w) * h * 4) fail("noise table data has the wrong size");
        GLuint t = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &t);
        glTextureStorage2D(t, 1, GL_RGBA8UI, w, h);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTextureSubImage2D(t, 0, 0, 0, w, h, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, texels.data());
        glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTextureUnit(n.at("unit").get<GLuint>(), t);
    }
}

// The mesh program's vertex array from mesh.bin as uniforms.json's "mesh" lays it out; returns the
// index count.
GLsizei bindMesh(const std::string& dir, const Json& doc, GLuint vao) {
    if (!doc.contains("mesh")) fail("this export has no mesh.bin (export with --mesh FILE)");
    const Json& mesh = doc["mesh"];
    const std::string bytes = readText(dir + "/" + mesh.at("file").get<std::string>());
    const std::size_t stride = mesh.at("vertexStride"), vertices = mesh.at("vertexCount"), indexOffset = mesh.at("indexOffset");
    const std::size_t indices = mesh.at("indexCount");
    if (mesh.at("indexType") != "GL_UNSIGNED_INT" || bytes.size() != indexOffset + 4 * indices || indexOffset != stride * vertices)
        fail("mesh.bin does not have the size uniforms.json gives");
    GLuint buffers[2] = {};
    glCreateBuffers(2, buffers);
    glNamedBufferStorage(buffers[0], static_cast<GLsizeiptr>(indexOffset), bytes.data(), 0);
    glNamedBufferStorage(buffers[1], static_cast<GLsizeiptr>(4 * indices), bytes.data() + indexOffset, 0);
    glVertexArrayVertexBuffer(vao, 0, buffers[0], mesh.at("vertexOffset").get<GLintptr>(), static_cast<GLsizei>(stride));
    glVertexArrayElementBuffer(vao, buffers[1]);
    for (const Json& a : mesh.at("attributes")) {
        const GLuint location = a.at("location");
        glEnableVertexArrayAttrib(vao, location);
        glVertexArrayAttribFormat(vao, location, a.at("components").get<GLint>(), GL_FLOAT, GL_FALSE, a.at("offset").get<GLuint>());
        glVertexArrayAttribBinding(vao, location, 0);
    }
    return static_cast<GLsizei>(indices);
}

int run(const std::string& dir, const std::string& name, const std::string& out, const std::string& heightFormat) {
    const Json doc = Json::parse(readText(dir + "/uniforms.json"));
    if (doc.at("format") != "relevo-shader-export" || doc.at("version") != 2) fail("not a version 2 Relevo export");
    const Json* program = nullptr;
    for (const Json& p : doc.at("programs"))
        if (p.at("name") == name) program = &p;
    if (!program) fail("no program " + name);
    const Json& draw = program->at("draw");
    if (draw.at("primitive") != "GL_PATCHES") fail("this host draws the surface programs only");
    makeContext();
    const GLuint gl = compileProgram(dir, program->at("files"));
    for (const Json& u : program->at("uniforms")) setUniform(gl, u);
    bindTextures(dir, doc, heightFormat);

    // The target the draw recipe names: RGBA8 colour, 24-bit depth, size[0] x size[1].
    const int w = doc.at("size")[0], h = doc.at("size")[1];
    GLuint fbo = 0, color = 0, depth = 0;
    glCreateFramebuffers(1, &fbo);
    glCreateRenderbuffers(1, &color);
    glNamedRenderbufferStorage(color, GL_RGBA8, w, h);
    glCreateRenderbuffers(1, &depth);
    glNamedRenderbufferStorage(depth, GL_DEPTH_COMPONENT24, w, h);
    glNamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glNamedFramebufferRenderbuffer(fbo, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) fail("incomplete framebuffer");
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, w, h);
    const Json& c = draw.at("clearColor");
    glClearColor(c[0].get<float>(), c[1].get<float>(), c[2].get<float>(), c[3].get<float>());
    glClearDepth(draw.at("clearDepth").get<double>());
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (draw.at("depthTest") != "GL_LESS") fail("unexpected depth test");
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glUseProgram(gl);
    glPatchParameteri(GL_PATCH_VERTICES, draw.at("patchVertices").get<int>());
    if (draw.at("vertexInput").is_object()) {  // the mesh program: glDrawElements over mesh.bin
        const GLsizei count = bindMesh(dir, doc, vao);
        // The draw's note: Mesa's llvmpipe drops tessellated vertices past ~65 536 a draw, so split there.
        const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        const GLsizei step = renderer && std::string(renderer).find("llvmpipe") != std::string::npos ? 60 : count;
        for (GLsizei first = 0; first < count; first += step)
            glDrawElements(GL_PATCHES, std::min(step, count - first), GL_UNSIGNED_INT,
                           reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first) * 4));
    } else {
        glDrawArraysInstanced(GL_PATCHES, draw.at("first").get<int>(), draw.at("count").get<int>(), draw.at("instances").get<int>());
    }
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) fail("GL error " + std::to_string(e));

    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    std::vector<std::uint8_t> topFirst(rgba.size());
    for (int y = 0; y < h; ++y)
        std::copy_n(rgba.begin() + static_cast<std::ptrdiff_t>(y) * w * 4, w * 4, topFirst.begin() + static_cast<std::ptrdiff_t>(h - 1 - y) * w * 4);
    auto output = OIIO::ImageOutput::create(out);
    if (!output || !output->open(out, OIIO::ImageSpec(w, h, 4, OIIO::TypeDesc::UINT8)) ||
        !output->write_image(OIIO::TypeDesc::UINT8, topFirst.data()) || !output->close())
        fail("cannot write " + out);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4 && argc != 6) {
        std::cerr << "usage: export_host DIR PROGRAM OUT.png [--height exr|png]\n";
        return 1;
    }
    try {
        return run(argv[1], argv[2], argv[3], argc == 6 ? argv[5] : "exr");
    } catch (const std::exception& e) {
        std::cerr << "export_host: " << e.what() << "\n";
        return 1;
    }
}
