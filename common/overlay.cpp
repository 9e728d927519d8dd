#define GL_GLEXT_PROTOTYPES // before any header includes GL/gl.h
#include "overlay.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <stb/stb_easy_font.h>

#include <algorithm>
#include <vector>

namespace gt {

namespace {
constexpr int kLineHeight = 12, kMargin = 4; // stb_easy_font's glyphs are 7 pixels tall

int text_width(const std::string &text) {
    return stb_easy_font_width(const_cast<char *>(text.c_str()));
}

// Lines wider than the window break at spaces; continuations are indented.
std::vector<OverlayLine> wrapped(const std::vector<OverlayLine> &lines, int width) {
    std::vector<OverlayLine> out;
    for (OverlayLine rest : lines) {
        for (bool first = true;; first = false) {
            if (!first) rest.text = "    " + rest.text;
            size_t cut = rest.text.size();
            while (text_width(rest.text.substr(0, cut)) > width - 2 * kMargin) {
                const size_t space = rest.text.rfind(' ', cut - 1);
                if (space == std::string::npos || space <= (first ? 0u : 4u)) break;
                cut = space;
            }
            out.push_back({rest.text.substr(0, cut), rest.highlight});
            if (cut >= rest.text.size()) break;
            rest.text = rest.text.substr(cut + 1);
        }
    }
    return out;
}
} // namespace

void draw_overlay(const std::vector<OverlayLine> &unwrapped, int width, int height) {
    const std::vector<OverlayLine> lines = wrapped(unwrapped, width);
    int panel_width = 0;
    for (const auto &l : lines)
        panel_width =
            std::max(panel_width, stb_easy_font_width(const_cast<char *>(l.text.c_str())));
    const int panel_height = static_cast<int>(lines.size()) * kLineHeight;

    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(0, width, height, 0, -1, 1); // y down, as stb_easy_font lays text out
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glMatrixMode(GL_TEXTURE);
    glPushMatrix();
    glLoadIdentity();
    glViewport(0, 0, width, height);
    GLint program = 0, active_unit = GL_TEXTURE0, units = 1;
    glGetIntegerv(GL_CURRENT_PROGRAM, &program); // glPushAttrib does not save the program
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active_unit);
    glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
    glUseProgram(0);
    for (int u = 0; u < units; ++u) { // a multitexture demo may leave any unit enabled
        glActiveTexture(GL_TEXTURE0 + u);
        glDisable(GL_TEXTURE_1D);
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_TEXTURE_3D);
        glDisable(GL_TEXTURE_CUBE_MAP);
    }
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_FOG);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

    glColor4f(0.0f, 0.0f, 0.0f, 0.6f);
    glRectf(0, 0, static_cast<float>(panel_width + 2 * kMargin),
            static_cast<float>(panel_height + 2 * kMargin));

    static std::vector<char> quads(64 * 1024);
    glEnableClientState(GL_VERTEX_ARRAY);
    for (size_t k = 0; k < lines.size(); ++k) {
        const auto &l = lines[k];
        if (l.highlight)
            glColor3f(1.0f, 0.85f, 0.3f);
        else
            glColor3f(1.0f, 1.0f, 1.0f);
        const int n = stb_easy_font_print(static_cast<float>(kMargin),
                                          static_cast<float>(kMargin + k * kLineHeight),
                                          const_cast<char *>(l.text.c_str()), nullptr, quads.data(),
                                          static_cast<int>(quads.size()));
        glVertexPointer(2, GL_FLOAT, 16, quads.data()); // x, y, z, color: 16 bytes a vertex
        glDrawArrays(GL_QUADS, 0, n * 4);
    }

    glMatrixMode(GL_TEXTURE);
    glPopMatrix();
    glActiveTexture(static_cast<GLenum>(active_unit));
    glUseProgram(static_cast<GLuint>(program));
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glPopClientAttrib();
    glPopAttrib();
}

} // namespace gt
