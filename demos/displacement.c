/* Slide "Displacement Mapping": a map displaces the surface at each position; per vertex this is
 * easy in a vertex shader, which reads the height texture itself (vertex texture fetch):
 *   p' = p + depth * h(s, t) * n        (n the grid's normal, z; h read at LOD 0)
 * shaders/displacement.vert on a 32 x 32 grid of a 16 x 16 height map, lit per vertex. Left:
 * displaced; right: the same grid, the same normals, depth 0 (what bump mapping does). From
 * above the two look alike; from the side only the displaced one has hills in its silhouette.
 * The vertex fetch is filtered like any texture: GL_NEAREST makes terraces.
 * Keys: C camera (above, side), F GL_TEXTURE_MAG_FILTER of the height map.
 * --set view=above|side --set filter=linear|nearest
 * Try:  ./gltexlab show displacement --set view=side */
#include "env_patterns.h"
#include "gt_demo.h"
#include "gt_draw.h"
#include "gt_shader.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { VIEW, FILTER };
static const gt_choice views[] = {{"above", 50}, {"side", 15}}; /* elevation, degrees */
static const gt_choice filters[] = {{"linear", GL_LINEAR}, {"nearest", GL_NEAREST}};
static const gt_option options[] = {{"view", 'c', "camera", GT_TOKENS(views)},
                                    {"filter", 'f', "GL_TEXTURE_MAG_FILTER", GT_TOKENS(filters)}};

#define TEX 16
#define GRID 32 /* two vertices per texel, at a quarter texel either side of its centre */
static const float depth = 0.375f,
                   clear_color[4] = {140 / 255.0f, 179 / 255.0f, 230 / 255.0f, 1}; /* whole bytes */
static const float sand[4] = {0.9f, 0.75f, 0.5f, 1}, model_ambient[4] = {0.2f, 0.2f, 0.2f, 1},
                   light_ambient[4] = {0.15f, 0.15f, 0.15f, 1};
static const double light_dir[4] = {-1.0, 1.2, 1.0, 0.0};
static unsigned char heights[TEX * TEX];
static gt_env_mesh grid; /* textures/env_patterns.h: in an order that needs no depth buffer */
static GLuint height_map, program;
static GLint depth_uniform;

static void matrices(int elevation, int right, double projection[16], double modelview[16]) {
    gt_ref_matrix_identity(projection); /* each half of the image its own centred camera */
    gt_ref_matrix_translate(projection, right ? 0.5 : -0.5, 0, 0);
    gt_ref_matrix_scale(projection, 0.5, 1, 1);
    gt_ref_matrix_frustum(projection, -0.6, 0.6, -0.6, 0.6, 1.5, 10);
    gt_ref_matrix_identity(modelview);
    gt_ref_matrix_translate(modelview, 0, 0, -3.6);
    gt_ref_matrix_rotate(modelview, elevation - 90, 1, 0, 0);
}

static void init(void) {
    GLint vertex_units = 0;
    glGetIntegerv(GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS, &vertex_units);
    if (vertex_units < 1) {
        fprintf(stderr, "displacement: GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS is 0: this GL cannot "
                        "read a texture in a vertex shader\n");
        exit(1);
    }
    gt_env_hill_map(heights, TEX);
    if (!grid.vertices) grid = gt_env_hill_grid(GRID, depth);
    glGenTextures(1, &height_map);
    glBindTexture(GL_TEXTURE_2D, height_map);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    /* Mipmaps and GL's initial min filter: at the shader's LOD 0 GL magnifies (lambda <= c = 0,
     * GL 2.1 section 3.8.8), so level 0 and the mag filter decide; another LOD would not. */
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_LUMINANCE8, TEX, TEX, GL_LUMINANCE, GL_UNSIGNED_BYTE,
                      heights);
    program = gt_shader_program("displacement.vert", "displacement.frag"); /* exits on error */
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "height_map"), 0);
    depth_uniform = glGetUniformLocation(program, "depth");
    glUseProgram(0);
}

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    const float light[4] = {(float)light_dir[0], (float)light_dir[1], (float)light_dir[2], 0};
    double projection[16], modelview[16];
    glClearColor(clear_color[0], clear_color[1], clear_color[2], clear_color[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity(); /* the light is given in eye space */
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, sand);
    glBindTexture(GL_TEXTURE_2D, height_map); /* unit 0, read by the vertex shader */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, opt[FILTER].gl);
    glUseProgram(program);
    for (int right = 0; right < 2; ++right) {
        matrices(opt[VIEW].gl, right, projection, modelview);
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixd(projection);
        glMatrixMode(GL_MODELVIEW);
        glLoadMatrixd(modelview);
        glUniform1f(depth_uniform, right ? 0.0f : depth); /* right: bump mapping's flat grid */
        gt_draw_mesh(&grid); /* glTexCoord2f, glNormal3dv, glVertex3dv per vertex (gt_draw.h) */
    }
    glUseProgram(0);
}

/* Per vertex what the shader computes: the height as the sampler returns it at LOD 0, whose
 * interval (times depth, plus the float rounding of depth * h) is the position's latitude, and
 * the lit colour with its float latitude (common/ref lighting); the triangle takes the largest. */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *texture;
    if (!texture)
        texture = gt_ref_texture_glu_mipmaps(GL_TEXTURE_2D, GL_LUMINANCE, TEX, TEX, 1, heights);
    gt_ref_sampler sampler = gt_ref_sampler_defaults(); /* GL_NEAREST_MIPMAP_LINEAR */
    sampler.mag_filter = opt[FILTER].gl;
    double identity[16], projection[16], modelview[16];
    gt_ref_matrix_identity(identity);
    gt_ref_lighting lighting = gt_ref_lighting_defaults();
    gt_ref_light_position(&lighting.lights[0], light_dir, identity);
    memcpy(lighting.ambient, sand, sizeof sand);
    memcpy(lighting.diffuse, sand, sizeof sand);
    memcpy(lighting.lights[0].ambient, light_ambient, sizeof light_ambient);
    memcpy(lighting.model_ambient, model_ambient, sizeof model_ambient);
    lighting.normalize = 1; /* the shader normalizes n */
    matrices(opt[VIEW].gl, 0, projection, modelview);
    gt_ref_scene *scene = gt_ref_scene_begin(expect, clear_color, projection, modelview);
    for (int right = 0; right < 2; ++right) {
        matrices(opt[VIEW].gl, right, projection, modelview);
        gt_ref_scene_projection(scene, projection);
        const double d = right ? 0.0 : depth, one[4] = {1, 1, 1, 1};
        gt_ref_vertex v[3];
        for (int k = 0; k < 3 * grid.triangle_count; ++k) {
            const gt_env_vertex *m = &grid.vertices[k];
            double h[4], lo[4], hi[4];
            gt_ref_texture_lookup_lod(expect, texture, &sampler, m->texcoord[0], m->texcoord[1],
                                      0.0, h, lo, hi);
            v[k % 3] = gt_ref_vertex_at(m->position[0], m->position[1], d * h[0], 1);
            v[k % 3].position_error = d * fmax(hi[0] - h[0], h[0] - lo[0]) + d * h[0] / (1 << 24);
            gt_ref_vertex_light(expect, &lighting, modelview, m->normal, one, &v[k % 3]);
            if (k % 3 == 2) gt_ref_scene_triangle(scene, v);
        }
    }
    gt_ref_scene_end(scene);
}

GT_DEMO(.name = "displacement", .title = "Displacement mapping: a vertex shader reads the height",
        GT_OPTIONS(options), .width = 512, .height = 256, .gl_version = "2.1", .init = init,
        .draw = draw, .reference = reference)
