// GLSL loading for the demos (gt_shader.h): read, compile, link; errors name file and line.
#define GL_GLEXT_PROTOTYPES
#include "gt_shader.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace {

[[noreturn]] void fail(const std::string &message) {
    std::fprintf(stderr, "%s\n", message.c_str());
    std::exit(1);
}

std::string read_file(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail("gt_shader: cannot read " + path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Mesa's GLSL log says "0:12(5): error: ..." (source string 0, line 12, column 5): each such
// line becomes "PATH:12:5: error: ...", as compilers print, so an editor jumps to it; other
// lines are kept, prefixed with the path.
std::string located(const std::string &log, const std::string &path) {
    static const std::regex mesa_location(R"(^\s*\d+:(\d+)\((\d+)\):\s*(.*)$)");
    std::istringstream lines(log);
    std::string line, out;
    while (std::getline(lines, line)) {
        if (line.empty()) continue;
        std::smatch m;
        if (std::regex_match(line, m, mesa_location))
            out += path + ":" + m[1].str() + ":" + m[2].str() + ": " + m[3].str() + "\n";
        else
            out += path + ": " + line + "\n";
    }
    return out;
}

GLuint compile(GLenum type, const std::string &path) {
    const std::string source = read_file(path);
    const GLuint shader = glCreateShader(type);
    const char *text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE, length = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
        glGetShaderInfoLog(shader, length, nullptr, &log[0]);
        fail(located(log.c_str(), path) + "gt_shader: " + path + " does not compile");
    }
    return shader;
}

} // namespace

extern "C" {

const char *gt_shader_dir(void) {
    const char *dir = std::getenv("GT_SHADER_DIR");
    return dir && *dir ? dir : GT_SHADER_DIR;
}

unsigned gt_shader_program(const char *vertex, const char *fragment) {
    const std::string dir = gt_shader_dir();
    const std::string vpath = dir + "/" + vertex, fpath = dir + "/" + fragment;
    const GLuint program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, vpath));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, fpath));
    glLinkProgram(program);
    GLint ok = GL_FALSE, length = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
        glGetProgramInfoLog(program, length, nullptr, &log[0]);
        // A link error belongs to the pair: name both.
        fail(located(log.c_str(), vpath + " + " + fpath) + "gt_shader: " + vpath + " and " + fpath +
             " do not link");
    }
    return program;
}

} // extern "C"
