#include "notes.hpp"

#include "gt_demo.h"
#include "mip_chain.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace gt {
namespace {
std::vector<std::string> *target = nullptr; // one demo a process, notes from its GL thread
}

NoteCapture::NoteCapture(std::vector<std::string> &into) : previous_(target) {
    target = &into;
}
NoteCapture::~NoteCapture() {
    target = previous_;
}

void add_distinct(std::vector<std::string> &into, const std::vector<std::string> &lines) {
    for (const auto &l : lines)
        if (std::find(into.begin(), into.end(), l) == into.end()) into.push_back(l);
}

} // namespace gt

namespace {
void note(std::string line) {
    while (!line.empty() && line.back() == '\n')
        line.pop_back();
    if (gt::target) {
        gt::target->push_back(line);
    } else {
        printf("%s\n", line.c_str());
        fflush(stdout);
    }
}
} // namespace

extern "C" void gt_note(const char *format, ...) {
    va_list args, again;
    va_start(args, format);
    va_copy(again, args);
    const int n = vsnprintf(nullptr, 0, format, args);
    va_end(args);
    std::string line(n > 0 ? static_cast<size_t>(n) : 0, '\0');
    if (n > 0) vsnprintf(line.data(), line.size() + 1, format, again);
    va_end(again);
    note(line);
}

extern "C" void gt_note_mip_chain(const char *label, const char *base_name, long base_texels) {
    note(std::string(label) + " " +
         gt::mip_chain_text(gt::gl_mip_chain(GL_TEXTURE_2D), base_name, base_texels));
}
