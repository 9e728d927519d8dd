/* Slides "Procedural textures and Perlin noise": the texture is a function, not an image.
 * Perlin's improved noise: hash the 8 lattice corners around p, dot each corner's gradient
 * with p's offset from it, blend with fade(f) = 6f^5 - 15f^4 + 10f^3 along x, y and z. Sums:
 *   fbm(p) = sum_k noise(2^k p) / 2^k        turbulence(p) = sum_k |noise(2^k p)| / 2^k
 *   marble = 1/2 + 1/2 sin(5 x + 4 turbulence(p))     (veins bent by turbulence)
 *   wood   = fract(10 r + fbm(p))                    (rings at radius r, wobbled)
 *   clouds = 1/2 + fbm(p)                            (the octaves themselves)
 * glsl: the GLSL 1.10 program shaders/procedural.frag computes it per pixel, from a lattice in
 * a 1D texture. baked: the same function in C (textures/perlin.c) computed once into a 32x32
 * texture and magnified: memory for resolution. Keys: T pattern, B source, O octaves.
 * --set pattern=marble|wood|clouds source=glsl|baked octaves=1..8
 * Try:  ./gltexlab show procedural --set pattern=wood --set source=baked */
#include "gt_demo.h"
#include "gt_shader.h"
#include "perlin.h"

#include <GL/gl.h>
#include <GL/glext.h>

enum { PATTERN, SOURCE, OCTAVES };
static const gt_choice patterns[] = {{"marble", GT_PROCEDURAL_MARBLE},
                                     {"wood", GT_PROCEDURAL_WOOD},
                                     {"clouds", GT_PROCEDURAL_CLOUDS}};
static const gt_choice sources[] = {{"glsl", 0}, {"baked", 1}};
static const double octave_counts[] = {4, 1};
static const gt_option options[] = {
    {"pattern", 't', "procedural texture", GT_TOKENS(patterns)},
    {"source", 'b', "GLSL per pixel or baked 32x32", GT_TOKENS(sources)},
    {"octaves", 'o', "octaves of noise", GT_NUMBER(1, 8, 1, octave_counts)}};

#define SCALE 4.0 /* lattice cells across the square */
#define BAKED 32
static gt_perlin_lattice lattice;
static unsigned char lattice_texels[256 * 4], baked[BAKED * BAKED * 3];
static GLuint tex[2], program; /* lattice, baked */

/* The baked texels of a pattern, made again only when the pattern changes. */
static const unsigned char *bake(int pattern, int octaves) {
    static int made_pattern = -1, made_octaves = -1;
    if (pattern != made_pattern || octaves != made_octaves)
        gt_procedural_bake(&lattice, pattern, octaves, SCALE, BAKED, baked);
    made_pattern = pattern, made_octaves = octaves;
    return baked;
}

static void init(void) {
    gt_perlin_lattice_make(&lattice, 2002);
    gt_perlin_lattice_texels(&lattice, lattice_texels);
    glGenTextures(2, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_1D, tex[0]); /* read at texel centres: no filtering */
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 256, 0, GL_RGBA, GL_UNSIGNED_BYTE, lattice_texels);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT); /* index mod 256 */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR); /* one level */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    program = gt_shader_program("procedural.vert", "procedural.frag"); /* exits on an error */
}

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (opt[SOURCE].gl == 0) { /* the function per pixel */
        glUseProgram(program);
        glBindTexture(GL_TEXTURE_1D, tex[0]);
        glUniform1i(glGetUniformLocation(program, "lattice"), 0);
        glUniform1i(glGetUniformLocation(program, "pattern"), opt[PATTERN].gl);
        glUniform1i(glGetUniformLocation(program, "octaves"), opt[OCTAVES].gl);
        glUniform1f(glGetUniformLocation(program, "scale"), (float)SCALE);
        glUniform1f(glGetUniformLocation(program, "z"), (float)GT_PROCEDURAL_Z);
        glUniform3fv(glGetUniformLocation(program, "from"), 1,
                     gt_procedural_colors[opt[PATTERN].gl][0]);
        glUniform3fv(glGetUniformLocation(program, "to"), 1,
                     gt_procedural_colors[opt[PATTERN].gl][1]);
    } else { /* the function once per texel, then an image like any other */
        glBindTexture(GL_TEXTURE_2D, tex[1]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, BAKED, BAKED, 0, GL_RGB, GL_UNSIGNED_BYTE,
                     bake(opt[PATTERN].gl, opt[OCTAVES].gl));
        glEnable(GL_TEXTURE_2D); /* GL_MODULATE by the initial white colour: the texel */
    }
    /* clang-format off */
    glBegin(GL_QUADS); /* identity matrices: the quad is the whole viewport */
    glTexCoord2f(0, 0); glVertex2f(-1, -1);
    glTexCoord2f(1, 0); glVertex2f(1, -1);
    glTexCoord2f(1, 1); glVertex2f(1, 1);
    glTexCoord2f(0, 1); glVertex2f(-1, 1);
    glEnd();
    /* clang-format on */
    glDisable(GL_TEXTURE_2D);
    glUseProgram(0);
}

static void reference(const gt_value *opt, gt_expect *expect) {
    const int pattern = opt[PATTERN].gl;
    if (opt[SOURCE].gl == 0) {
        gt_ref_procedural p = {pattern,
                               opt[OCTAVES].gl,
                               SCALE,
                               GT_PROCEDURAL_Z,
                               lattice.permutation,
                               lattice.gradient,
                               {0},
                               {0}};
        for (int c = 0; c < 3; ++c) {
            p.from[c] = gt_procedural_colors[pattern][0][c];
            p.to[c] = gt_procedural_colors[pattern][1][c];
        }
        gt_expect_procedural_quad(expect, &p, 0, 0, 1, 1);
        return;
    }
    gt_ref_texture *texture = gt_ref_texture_2d(BAKED, BAKED, 3, bake(pattern, opt[OCTAVES].gl));
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.min_filter = sampler.mag_filter = GL_LINEAR;
    gt_expect_fullscreen_quad(expect, texture, &sampler, 0, 0, 1, 1);
    gt_ref_texture_free(texture);
}

GT_DEMO(.name = "procedural", .title = "Procedural textures: Perlin noise in GLSL and baked",
        GT_OPTIONS(options), .width = 128, .height = 128, .gl_version = "2.0", .init = init,
        .draw = draw, .reference = reference)
