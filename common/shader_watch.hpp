// The window's side of gt_shader.h: programs loaded with gt_shader_program are watched, and a
// shader file edited while the window is open is compiled and linked again. A good edit
// replaces the program's code in the same program object (the demo keeps its handle; the
// uniforms it set keep their values); a broken one leaves the last good program running and
// hands back the driver's log, which the window shows.
#pragma once

#include <string>
#include <vector>

namespace gt {

// Whether any program was loaded (the window then polls the files).
bool shaders_watched();

struct ShaderReload {
    bool changed = false;              // a file changed since the last poll
    std::vector<std::string> reloaded; // "VERT + FRAG" of each program replaced
    std::string error;                 // the log of a broken edit (FILE:LINE:COLUMN: ...)
};

// Checks every watched program's files (modification time and size); recompiles those that
// changed. A context must be current. Never exits.
ShaderReload reload_changed_shaders();

} // namespace gt

namespace gt {

// The programs gt_shader_program made, in order, and their files.
struct WatchedProgram {
    unsigned program;
    std::string vertex_path, fragment_path;
};
std::vector<WatchedProgram> watched_programs();

// The text of a shader file (empty if it cannot be read).
std::string read_shader_file(const std::string &path);

// Replaces program's code by the two sources given (named by their files in messages), keeping
// the values of its uniforms; false and the driver's log in *error if they do not compile or
// link (program then holds no working code: rebuild it from its files). A context is current.
bool rebuild_program(unsigned program, const std::string &vertex_path,
                     const std::string &vertex_source, const std::string &fragment_path,
                     const std::string &fragment_source, std::string *error);

// One-token changes of a shader's source, for the shader mutation test: every numeric literal
// (a float c becomes c + 1, an integer n becomes n + 1) and every arithmetic, relational and
// logical operator (+ and -, * and /, < and >, <= and >=, == and !=, && and ||, and their
// assignment forms swap), outside comments and preprocessor lines. ++ and -- are left alone:
// swapped, a loop never ends, which no image can show.
struct ShaderMutant {
    int line = 0, column = 0; // 1-based, of the token
    std::string from, to;
    std::string source; // the whole mutated text
};
std::vector<ShaderMutant> shader_mutants(const std::string &source);

} // namespace gt
