#include "gl_state.hpp"

#include "ref/mipmap.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

extern "C" void gt_draw_window_coordinates(int width, int height); // gt_draw.h, below

namespace gt {

void gl_window_coordinates(int width, int height) {
    ::gt_draw_window_coordinates(width, height);
}

void gl_apply_sampler(unsigned target, const ref::Sampler &s) {
    glTexParameteri(target, GL_TEXTURE_WRAP_S, s.wrap_s);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, s.wrap_t);
    glTexParameteri(target, GL_TEXTURE_WRAP_R, s.wrap_r);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, s.min_filter);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, s.mag_filter);
    const float border[4] = {
        static_cast<float>(s.border.r / 255), static_cast<float>(s.border.g / 255),
        static_cast<float>(s.border.b / 255), static_cast<float>(s.border.a / 255)};
    glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, border);
    glTexParameterf(target, GL_TEXTURE_LOD_BIAS, static_cast<float>(s.lod_bias));
    glTexParameterf(target, GL_TEXTURE_MIN_LOD, static_cast<float>(s.min_lod));
    glTexParameterf(target, GL_TEXTURE_MAX_LOD, static_cast<float>(s.max_lod));
    glTexParameteri(target, GL_TEXTURE_BASE_LEVEL, s.base_level);
    glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, s.max_level);
    glTexParameterf(target, GL_TEXTURE_MAX_ANISOTROPY_EXT, static_cast<float>(s.max_anisotropy));
}

void gl_upload_levels(unsigned image_target, const ref::Texture &tex, int face) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int l = 0; l < tex.level_count(); ++l) {
        const ref::Level &level = tex.level(l, face);
        const ref::ClientImage image = ref::client_image_of(level, tex.base_format);
        glTexImage2D(image_target, l, tex.base_format, level.width, level.height, 0,
                     tex.base_format, GL_UNSIGNED_BYTE, image.bytes.data());
    }
}

void gl_draw_projective_quad(const ref::ProjectiveMap &map, int x0, int y0, int w, int h) {
    const int xs[4] = {x0, x0 + w, x0 + w, x0};
    const int ys[4] = {y0, y0, y0 + h, y0 + h};
    glBegin(GL_QUADS);
    for (int v = 0; v < 4; ++v) {
        const glm::dvec4 c = map.homogeneous(xs[v], ys[v]);
        glTexCoord4d(c.x, c.y, c.z, c.w);
        glVertex2i(xs[v], ys[v]);
    }
    glEnd();
}

Image gl_render_tiles(const std::vector<GlTile> &tiles, int width, int height,
                      HeadlessContext &context) {
    gl_window_coordinates(width, height);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    std::vector<GLuint> names(tiles.size());
    glGenTextures(static_cast<GLsizei>(names.size()), names.data());
    for (size_t k = 0; k < tiles.size(); ++k) {
        const GlTile &t = tiles[k];
        glBindTexture(GL_TEXTURE_2D, names[k]);
        gl_upload_levels(GL_TEXTURE_2D, *t.texture);
        gl_apply_sampler(GL_TEXTURE_2D, *t.sampler);
        gl_draw_projective_quad(*t.map, t.x0, t.y0, t.width, t.height);
    }
    Image image = context.read_pixels();
    glDeleteTextures(static_cast<GLsizei>(names.size()), names.data());
    glDisable(GL_TEXTURE_2D);
    return image;
}

} // namespace gt

// Declared in gt_draw.h for the demos' C helpers (the harness links this library); its
// header is not included here, since it needs the texture generators' include path.
extern "C" void gt_draw_window_coordinates(int width, int height) {
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, width, 0, height, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}
