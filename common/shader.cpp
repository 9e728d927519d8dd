// GLSL loading for the demos (gt_shader.h): read, compile, link; errors name file and line.
// Programs are remembered so the window can reload them when their files change
// (shader_watch.hpp).
#define GL_GLEXT_PROTOTYPES
#include "gt_shader.h"
#include "shader_watch.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

[[noreturn]] void fail(const std::string &message) {
    std::fprintf(stderr, "%s\n", message.c_str());
    std::exit(1);
}

std::optional<std::string> read_file(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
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

// A shader object from source (read from path), or 0 and the reason in *error.
GLuint compile_source(GLenum type, const std::string &path, const std::string &source,
                      std::string *error) {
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
        glDeleteShader(shader);
        *error = located(log.c_str(), path) + "gt_shader: " + path + " does not compile";
        return 0;
    }
    return shader;
}
GLuint compile(GLenum type, const std::string &path, std::string *error) {
    const auto source = read_file(path);
    if (!source) {
        *error = "gt_shader: cannot read " + path;
        return 0;
    }
    return compile_source(type, path, *source, error);
}

// Links program from the two files; on failure returns false with the log in *error (the
// program object is then not linked).
bool link_shaders(GLuint program, GLuint vs, GLuint fs, const std::string &vpath,
                  const std::string &fpath, std::string *error);
bool build(GLuint program, const std::string &vpath, const std::string &fpath, std::string *error) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vpath, error);
    if (!vs) return false;
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fpath, error);
    if (!fs) {
        glDeleteShader(vs);
        return false;
    }
    return link_shaders(program, vs, fs, vpath, fpath, error);
}
bool link_shaders(GLuint program, GLuint vs, GLuint fs, const std::string &vpath,
                  const std::string &fpath, std::string *error) {
    GLint count = 0;
    glGetProgramiv(program, GL_ATTACHED_SHADERS, &count);
    std::vector<GLuint> old(static_cast<size_t>(count));
    if (count) glGetAttachedShaders(program, count, nullptr, old.data());
    for (GLuint s : old) // flagged for deletion when attached: detaching deletes them
        glDetachShader(program, s);
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glDeleteShader(vs); // deleted with the program, or when an edit replaces them
    glDeleteShader(fs);
    glLinkProgram(program);
    GLint ok = GL_FALSE, length = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
        glGetProgramInfoLog(program, length, nullptr, &log[0]);
        // A link error belongs to the pair: name both.
        *error = located(log.c_str(), vpath + " + " + fpath) + "gt_shader: " + vpath + " and " +
                 fpath + " do not link";
        return false;
    }
    return true;
}

// What a file was when last read: a change of either means an edit.
struct Stamp {
    long long seconds = 0, nanoseconds = 0, size = -1;
    bool operator==(const Stamp &o) const {
        return seconds == o.seconds && nanoseconds == o.nanoseconds && size == o.size;
    }
};
Stamp stamp(const std::string &path) {
    struct stat st {};
    if (stat(path.c_str(), &st) != 0) return {};
    return {static_cast<long long>(st.st_mtim.tv_sec), static_cast<long long>(st.st_mtim.tv_nsec),
            static_cast<long long>(st.st_size)};
}

struct Watched {
    GLuint program;
    std::string vpath, fpath;
    Stamp vstamp, fstamp;
};
std::vector<Watched> &watched() {
    static std::vector<Watched> programs;
    return programs;
}

// The values of program's active uniforms (the samplers' units, what init() set), to set
// again after a relink resets them.
struct UniformValue {
    std::string name;
    GLenum type;
    GLint size;
    std::vector<GLfloat> f;
    std::vector<GLint> i;
};
bool is_float_type(GLenum t) {
    switch (t) {
    case GL_FLOAT:
    case GL_FLOAT_VEC2:
    case GL_FLOAT_VEC3:
    case GL_FLOAT_VEC4:
    case GL_FLOAT_MAT2:
    case GL_FLOAT_MAT3:
    case GL_FLOAT_MAT4:
        return true;
    default:
        return false;
    }
}
std::vector<UniformValue> save_uniforms(GLuint program) {
    std::vector<UniformValue> values;
    GLint count = 0;
    glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
    for (GLint k = 0; k < count; ++k) {
        char name[256];
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(program, static_cast<GLuint>(k), sizeof name, nullptr, &size, &type,
                           name);
        if (std::string(name).compare(0, 3, "gl_") == 0) continue;
        std::string base = name;
        if (base.size() > 3 && base.compare(base.size() - 3, 3, "[0]") == 0)
            base.resize(base.size() - 3);
        for (GLint e = 0; e < size; ++e) {
            const std::string n = size > 1 ? base + "[" + std::to_string(e) + "]" : base;
            const GLint location = glGetUniformLocation(program, n.c_str());
            if (location < 0) continue;
            UniformValue v{n, type, 1, {}, {}};
            if (is_float_type(type)) {
                v.f.resize(16);
                glGetUniformfv(program, location, v.f.data());
            } else {
                v.i.resize(4);
                glGetUniformiv(program, location, v.i.data());
            }
            values.push_back(v);
        }
    }
    return values;
}
void restore_uniforms(GLuint program, const std::vector<UniformValue> &values) {
    GLint current = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &current);
    glUseProgram(program);
    for (const auto &v : values) {
        const GLint l = glGetUniformLocation(program, v.name.c_str());
        if (l < 0) continue; // the edit removed it
        switch (v.type) {
        case GL_FLOAT:
            glUniform1fv(l, 1, v.f.data());
            break;
        case GL_FLOAT_VEC2:
            glUniform2fv(l, 1, v.f.data());
            break;
        case GL_FLOAT_VEC3:
            glUniform3fv(l, 1, v.f.data());
            break;
        case GL_FLOAT_VEC4:
            glUniform4fv(l, 1, v.f.data());
            break;
        case GL_FLOAT_MAT2:
            glUniformMatrix2fv(l, 1, GL_FALSE, v.f.data());
            break;
        case GL_FLOAT_MAT3:
            glUniformMatrix3fv(l, 1, GL_FALSE, v.f.data());
            break;
        case GL_FLOAT_MAT4:
            glUniformMatrix4fv(l, 1, GL_FALSE, v.f.data());
            break;
        case GL_INT_VEC2:
        case GL_BOOL_VEC2:
            glUniform2iv(l, 1, v.i.data());
            break;
        case GL_INT_VEC3:
        case GL_BOOL_VEC3:
            glUniform3iv(l, 1, v.i.data());
            break;
        case GL_INT_VEC4:
        case GL_BOOL_VEC4:
            glUniform4iv(l, 1, v.i.data());
            break;
        default:
            glUniform1iv(l, 1, v.i.data());
            break; // int, bool, samplers
        }
    }
    glUseProgram(static_cast<GLuint>(current));
}

} // namespace

namespace gt {

bool shaders_watched() {
    return !watched().empty();
}

ShaderReload reload_changed_shaders() {
    ShaderReload result;
    for (auto &w : watched()) {
        const Stamp vs = stamp(w.vpath), fs = stamp(w.fpath);
        if (vs == w.vstamp && fs == w.fstamp) continue;
        w.vstamp = vs, w.fstamp = fs; // a broken edit is tried once, until the next change
        result.changed = true;
        // First in a scratch program, so a broken edit never touches the running one.
        std::string error;
        const GLuint scratch = glCreateProgram();
        const bool ok = build(scratch, w.vpath, w.fpath, &error);
        glDeleteProgram(scratch); // and its shaders, flagged for deletion
        if (!ok) {
            result.error += error + "\n";
            continue;
        }
        const auto uniforms = save_uniforms(w.program);
        if (!build(w.program, w.vpath, w.fpath, &error)) { // a file changed again meanwhile
            result.error += error + "\n";
            continue;
        }
        restore_uniforms(w.program, uniforms);
        result.reloaded.push_back(w.vpath + " + " + w.fpath);
    }
    while (!result.error.empty() && result.error.back() == '\n')
        result.error.pop_back();
    return result;
}

std::vector<WatchedProgram> watched_programs() {
    std::vector<WatchedProgram> out;
    for (const auto &w : watched())
        out.push_back({w.program, w.vpath, w.fpath});
    return out;
}

std::string read_shader_file(const std::string &path) {
    return read_file(path).value_or(std::string());
}

bool rebuild_program(unsigned program, const std::string &vertex_path,
                     const std::string &vertex_source, const std::string &fragment_path,
                     const std::string &fragment_source, std::string *error) {
    const auto uniforms = save_uniforms(program);
    const GLuint vs = compile_source(GL_VERTEX_SHADER, vertex_path, vertex_source, error);
    if (!vs) return false;
    const GLuint fs = compile_source(GL_FRAGMENT_SHADER, fragment_path, fragment_source, error);
    if (!fs) {
        glDeleteShader(vs);
        return false;
    }
    // A scratch program first: a pair that does not link leaves program as it was.
    const GLuint scratch = glCreateProgram();
    glAttachShader(scratch, vs);
    glAttachShader(scratch, fs);
    glLinkProgram(scratch);
    GLint ok = GL_FALSE, length = 0;
    glGetProgramiv(scratch, GL_LINK_STATUS, &ok);
    if (!ok) {
        glGetProgramiv(scratch, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
        glGetProgramInfoLog(scratch, length, nullptr, &log[0]);
        *error = located(log.c_str(), vertex_path + " + " + fragment_path) +
                 "gt_shader: " + vertex_path + " and " + fragment_path + " do not link";
    }
    glDetachShader(scratch, vs);
    glDetachShader(scratch, fs);
    glDeleteProgram(scratch);
    if (!ok) {
        glDeleteShader(vs);
        glDeleteShader(fs);
        return false;
    }
    if (!link_shaders(program, vs, fs, vertex_path, fragment_path, error)) return false;
    restore_uniforms(program, uniforms);
    return true;
}

} // namespace gt

extern "C" {

const char *gt_shader_dir(void) {
    const char *dir = std::getenv("GT_SHADER_DIR");
    return dir && *dir ? dir : GT_SHADER_DIR;
}

unsigned gt_shader_program(const char *vertex, const char *fragment) {
    const std::string dir = gt_shader_dir();
    const std::string vpath = dir + "/" + vertex, fpath = dir + "/" + fragment;
    const Stamp vs = stamp(vpath), fs = stamp(fpath);
    const GLuint program = glCreateProgram();
    std::string error;
    if (!build(program, vpath, fpath, &error)) fail(error);
    watched().push_back({program, vpath, fpath, vs, fs});
    return program;
}

} // extern "C"
