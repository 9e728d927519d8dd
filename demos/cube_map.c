/* Slide "Cube mapping": compute the reflection vector r; the largest |component| picks the
 * face, the other two divided by it give the coordinates (GL 2.1 table 3.21):
 *   +X: (sc, tc, ma) = (-rz, -ry, rx)   -X: (rz, -ry, rx)   +Y: (rx, rz, ry)   -Y: (rx, -rz, ry)
 *   +Z: (rx, -ry, rz)                   -Z: (-rx, -ry, rz)  s = (sc / |ma| + 1) / 2, t likewise
 * The slide's r = (5, -1, 2): +X, (ry, rz) / 5 = (-1/5, 2/5); GL's s = (-2/5 + 1) / 2 = 0.3,
 * t = (1/5 + 1) / 2 = 0.6. A tinted mirror torus, GL_REFLECTION_MAP on s, t, r, mipmapped with
 * glGenerateMipmap. F cube faces: uploaded (glTexImage2D, a procedural sky) or rendered (a room
 * drawn into each face through a framebuffer object every frame). Mouse drag / wheel: turn.
 * --set faces=uploaded|rendered
 * Try:  ./gltexlab show cube_map --set faces=rendered */
#include "gt_demo.h"
#include "gt_env_gl.h"

#include <GL/gl.h>
#include <GL/glext.h>

enum { FACES };
static const gt_choice sources[] = {{"uploaded", 0}, {"rendered", 1}};
static const gt_option options[] = {{"faces", 'f', "cube map faces", GT_TOKENS(sources)}};

#define FACE GT_ENV_ROOM
static unsigned char faces[2][6][FACE * FACE * 3]; /* uploaded (a sky), rendered (a room) */
static const float clear_color[4] = {0.1f, 0.1f, 0.15f, 1.0f}, tint[4] = {0.9f, 0.95f, 1.0f, 1};
static gt_env_mesh torus;
static GLuint tex[2], fbo; /* uploaded, rendered */

static void matrices(double projection[16], double modelview[16]) {
    const gt_view view = gt_current_view();
    gt_env_camera(projection, modelview, 0, 4.5);
    gt_ref_matrix_rotate(modelview, view.pitch - 55, 1, 0, 0);
    gt_ref_matrix_rotate(modelview, view.yaw + 20, 0, 0, 1);
}

/* Each face of the rendered cube map: attached to the framebuffer object, then drawn. */
static void render_room(void) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    for (int f = 0; f < 6; ++f) {
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                               GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, tex[1], 0);
        gt_env_draw_room_face(f); /* glViewport, glOrtho, its wall glClear'ed, glRecti */
    }
    glBindFramebuffer(GL_FRAMEBUFFER, gt_target_framebuffer());
}

static void init(void) {
    for (int f = 0; f < 6; ++f) {
        gt_env_cube_face(f, FACE, faces[0][f]);
        gt_env_room_face(f, faces[1][f]);
    }
    torus = gt_env_torus(1.0, 0.4, 48, 24);
    glGenTextures(2, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int k = 0; k < 2; ++k) {
        glBindTexture(GL_TEXTURE_CUBE_MAP, tex[k]);
        for (int f = 0; f < 6; ++f)
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB8, FACE, FACE, 0, GL_RGB,
                         GL_UNSIGNED_BYTE, k ? NULL : faces[0][f]);
    }
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[0]);
    glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
    glGenFramebuffers(1, &fbo);
}

static void draw(const gt_value *opt, int width, int height) {
    const int rendered = opt[FACES].gl;
    if (rendered) {
        render_room();
        glBindTexture(GL_TEXTURE_CUBE_MAP, tex[1]);
        glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
        glViewport(0, 0, width, height);
    }
    double projection[16], modelview[16];
    matrices(projection, modelview);
    glClearColor(clear_color[0], clear_color[1], clear_color[2], clear_color[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(modelview);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[rendered]);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glEnable(GL_TEXTURE_GEN_S), glEnable(GL_TEXTURE_GEN_T), glEnable(GL_TEXTURE_GEN_R);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glColor4fv(tint);
    gt_env_draw_front(&torus, modelview, NULL, 0); /* glNormal3dv, glVertex3dv: no glTexCoord */
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDisable(GL_TEXTURE_GEN_S), glDisable(GL_TEXTURE_GEN_T), glDisable(GL_TEXTURE_GEN_R);
}

/* The faces as GL holds them (the room is what render_room draws, byte for byte), the levels
 * as this driver's glGenerateMipmap makes them, r per vertex with its float latitude. */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *cubes[2];
    for (int k = 0; k < 2 && !cubes[1]; ++k) { /* once */
        const unsigned char *f[6] = {faces[k][0], faces[k][1], faces[k][2],
                                     faces[k][3], faces[k][4], faces[k][5]};
        cubes[k] = gt_ref_texture_cube(GL_RGB, FACE, f);
        gt_ref_texture_generate_mipmaps(expect, cubes[k]);
    }
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.min_filter = GL_LINEAR_MIPMAP_LINEAR;
    sampler.wrap_s = sampler.wrap_t = GL_CLAMP_TO_EDGE;
    const gt_ref_texenv env = gt_ref_texenv_defaults(); /* GL_MODULATE */
    gt_ref_texgen gen = gt_ref_texgen_defaults();
    for (int c = 0; c < 3; ++c)
        gen.enabled[c] = 1, gen.mode[c] = GL_REFLECTION_MAP;
    double projection[16], modelview[16];
    matrices(projection, modelview);
    gt_ref_scene *scene = gt_ref_scene_begin(expect, clear_color, projection, modelview);
    gt_ref_scene_unit(scene, 0, cubes[opt[FACES].gl], &sampler, &env);
    gt_env_ref_front(scene, expect, &torus, modelview, NULL, tint, NULL, &gen);
    gt_ref_scene_end(scene);
}

GT_DEMO(.name = "cube_map", .title = "Cube mapping: the reflection vector picks a face",
        GT_OPTIONS(options), .width = 256, .height = 256, .orbit = 1, .gl_version = "1.3",
        .gl_extensions = "GL_ARB_framebuffer_object", .init = init, .draw = draw,
        .reference = reference)
