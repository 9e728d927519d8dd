/* C API of the software reference (common/ref, C++17 + GLM), for the demos' reference().
 *
 * Coordinates follow GL: pixel (x, y) counts from the bottom-left; s, t are texture
 * coordinates; lambda is the level of detail (log2 of texels per pixel). Colors are floats in
 * [0, 1] as glColor4f takes them. Matrices are column-major double[16], as glLoadMatrixd takes
 * them. Errors (a bad token, an incomplete texture) are recorded in the expectation and
 * reported by the harness with the demo's name; the functions never abort. */
#ifndef GT_REF_H
#define GT_REF_H

#ifdef __cplusplus
extern "C" {
#endif

typedef struct gt_ref_texture gt_ref_texture;
typedef struct gt_expect gt_expect;

/* A 2D texture, level 0 only. components: 3 (RGB, alpha reads 1) or 4 (RGBA); texels are
 * rows bottom-up, as glTexImage2D takes them with GL_UNPACK_ALIGNMENT 1. */
gt_ref_texture *gt_ref_texture_2d(int width, int height, int components,
                                  const unsigned char *texels);
void gt_ref_texture_free(gt_ref_texture *texture);

/* Level 0 of a GL_TEXTURE_1D, _2D or _3D texture in format GL_RGB, GL_RGBA, GL_LUMINANCE,
 * GL_LUMINANCE_ALPHA or GL_ALPHA (height, depth 1 where unused), as glTexImage*D takes it. */
gt_ref_texture *gt_ref_texture_image(int target, int format, int width, int height, int depth,
                                     const unsigned char *texels);
/* A cube map, level 0 of each face, faces[0..5] in the order +X, -X, +Y, -Y, +Z, -Z. */
gt_ref_texture *gt_ref_texture_cube(int format, int size, const unsigned char *const faces[6]);
/* Every level exactly as gluBuild1DMipmaps / gluBuild2DMipmaps / gluBuild3DMipmaps builds
 * and uploads it (the power-of-two resample included). */
gt_ref_texture *gt_ref_texture_glu_mipmaps(int target, int format, int width, int height, int depth,
                                           const unsigned char *texels);
/* Adds levels 1.. to texture as glGenerateMipmap (or GL_GENERATE_MIPMAP) does on the driver
 * the expectation is for (llvmpipe or softpipe). */
void gt_ref_texture_generate_mipmaps(gt_expect *expect, gt_ref_texture *texture);
/* glTexImage1D/2D of one more level of a GL_TEXTURE_1D or _2D texture made above: level
 * `level` (0 .. 14; 0 replaces the base image) becomes width x height texels (height 1 for 1D)
 * in the texture's format, as glTexImage2D(target, level, ...) stores it, one call a level.
 * Any sizes are kept, as GL keeps them: if the levels a mipmapped min filter reads do not halve
 * from the base level (GL 2.1 section 3.8.10: each max(1, floor(base / 2^k)), none missing),
 * sampling is refused with the level that breaks the chain, where GL would draw the unit as
 * untextured. A bad call (a level out of range, a size <= 0, NULL texels, a 3D or cube map
 * texture) leaves the texture unusable: its next use reports the call and the reason. */
void gt_ref_texture_set_level(gt_ref_texture *texture, int level, int width, int height,
                              const unsigned char *texels);

/* The sampling state of a texture object and its unit. Start from gt_ref_sampler_defaults()
 * (GL's initial state) and set what the demo sets with glTexParameter / glTexEnv. */
typedef struct gt_ref_sampler {
    int wrap_s, wrap_t, wrap_r; /* GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP, _TO_EDGE, _TO_BORDER */
    int min_filter;             /* GL_NEAREST, GL_LINEAR, or one of the four mipmapped filters */
    int mag_filter;             /* GL_NEAREST or GL_LINEAR */
    float border_color[4];      /* GL_TEXTURE_BORDER_COLOR */
    float lod_bias;             /* GL_TEXTURE_LOD_BIAS of the texture plus that of the unit */
    float min_lod, max_lod;     /* GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD */
    int base_level, max_level;  /* GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL */
    float max_anisotropy;       /* GL_TEXTURE_MAX_ANISOTROPY_EXT */
} gt_ref_sampler;

gt_ref_sampler gt_ref_sampler_defaults(void);

int gt_expect_width(const gt_expect *expect);
int gt_expect_height(const gt_expect *expect);

/* Pixel (x, y) shows the texture at (s, t), whose derivatives along window x and y are
 * (dsdx, dtdx) and (dsdy, dtdy): records the ideal color (lambda from GL's rho) and the
 * interval any conforming implementation may produce there (any rho the spec allows). */
/* A lookup at an explicit level of detail, as a vertex shader's texture2DLod(sampler, st, lod)
 * makes it (no derivatives: lod is lambda; GL 2.1 section 3.8.8 picks the mag filter for
 * lod <= c): value is the spec's ideal, [lo, hi] every value a conforming implementation may
 * return (8 bits of sub-texel precision, filter arithmetic), all in [0, 1], unrounded (the
 * shader keeps it in float). */
void gt_ref_texture_lookup_lod(gt_expect *expect, const gt_ref_texture *texture,
                               const gt_ref_sampler *sampler, double s, double t, double lod,
                               double value[4], double lo[4], double hi[4]);

void gt_expect_texture_2d(gt_expect *expect, int x, int y, const gt_ref_texture *texture,
                          const gt_ref_sampler *sampler, double s, double t, double dsdx,
                          double dtdx, double dsdy, double dtdy);

/* A quad that fills the viewport, texcoords (s0, t0) at its bottom-left corner and (s1, t1)
 * at its top-right, linear across (an orthographic quad: GL interpolates them affinely).
 * Pixel (x, y) samples at its center: s = s0 + (x + 1/2) / W * (s1 - s0), t likewise, with
 * lambda = log2(rho), rho = max(|ds/dx| * w, |dt/dy| * h) (GL 2.1 eq. 3.17 for this map); an
 * implementation may use any rho the spec allows (up to |ds/dx| * w + |dt/dy| * h). */
void gt_expect_fullscreen_quad(gt_expect *expect, const gt_ref_texture *texture,
                               const gt_ref_sampler *sampler, double s0, double t0, double s1,
                               double t1);

/* Pixel (x, y) is a plain color (clear color, untextured geometry): the float color GL writes
 * as the nearest byte (within half a float's precision of a tie either way). */
void gt_expect_color(gt_expect *expect, int x, int y, const float rgba[4]);
/* The same, naming where the color comes from ("clear color", "glColor"): a failing pixel's
 * message says "value from: clear color (0.3, 0.3, 0.3, 1)". */
void gt_expect_color_from(gt_expect *expect, int x, int y, const float rgba[4], const char *source);

/* glTexEnv state of a unit. Start from gt_ref_texenv_defaults() (GL_MODULATE, and GL's
 * initial GL_COMBINE state). */
typedef struct gt_ref_texenv {
    int mode;       /* GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE */
    float color[4]; /* GL_TEXTURE_ENV_COLOR */
    int combine_rgb, combine_alpha;
    int source_rgb[3], operand_rgb[3], source_alpha[3], operand_alpha[3];
    float rgb_scale, alpha_scale;
} gt_ref_texenv;

gt_ref_texenv gt_ref_texenv_defaults(void);

/* A scene of triangles and quads, drawn in order without depth test into the whole image,
 * rasterized and textured as GL does (perspective-correct, per-quad LOD, up to three units
 * chained by their texture environments). Begin, set units, add primitives, end. */
typedef struct gt_ref_scene gt_ref_scene;

typedef struct gt_ref_vertex {
    double position[4];    /* object coordinates, as glVertex4d */
    double color[4];       /* glColor4d, [0, 1] */
    double texcoord[3][4]; /* glMultiTexCoord4d for units 0..2 */
    /* How far GL's float values at this vertex may be from the ones above (0: GL gets them as
     * given). A primitive takes the largest over its vertices, and at least the scene's
     * gt_ref_scene_*_latitude. gt_ref_vertex_light and gt_ref_vertex_texgen fill them in. */
    double color_error[4];    /* [0, 1] units, per channel */
    double texcoord_error[3]; /* per unit, each of s, t, r, q; infinite: unspecified */
    double position_error;    /* object units, each of x, y, z (as the scene's, below) */
} gt_ref_vertex;

/* glVertex4d(x, y, z, w) with GL's initial current values: colour white, every unit's
 * texcoord (0, 0, 0, 1), no latitude. */
gt_ref_vertex gt_ref_vertex_at(double x, double y, double z, double w);

gt_ref_scene *gt_ref_scene_begin(gt_expect *expect, const float clear_color[4],
                                 const double projection[16], const double modelview[16]);
/* Unit 0..2 textures with texture, sampler and env (glEnable of the texture's target). A NULL
 * texture (one that could not be made) is reported with its reason. */
void gt_ref_scene_unit(gt_ref_scene *scene, int unit, const gt_ref_texture *texture,
                       const gt_ref_sampler *sampler, const gt_ref_texenv *env);
/* glDisable of the unit's texture target: the unit passes its color through. */
void gt_ref_scene_disable_unit(gt_ref_scene *scene, int unit);
/* This scene is a second pass over first (a scene begun and described, not ended: this call
 * takes it over and frees it), as the multipass light map draws it: with glEnable(GL_BLEND),
 * glBlendFunc(sfactor, dfactor) and glDepthFunc(GL_EQUAL); gt_ref_scene_end of this scene
 * ends both. Its fragments pass the depth test where the first pass shows its
 * shape same_as (0-based count of its gt_ref_scene_triangle / _quad calls) drawn again with the
 * same vertices, and fail where anything else shows. Factors: sfactor GL_ZERO, GL_ONE,
 * GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA; dfactor GL_ZERO,
 * GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA. */
void gt_ref_scene_second_pass(gt_ref_scene *scene, gt_ref_scene *first, int sfactor, int dfactor,
                              int same_as);
/* glColorMask(red, green, blue, alpha) after the clear, for the whole frame: a channel not
 * written keeps the clear colour's value. */
void gt_ref_scene_color_mask(gt_ref_scene *scene, int red, int green, int blue, int alpha);
/* glUseProgram of shaders/bump.vert + bump.frag (on: 1) or 0: the primitives added from now
 * on are shaded as that program does, rgb = max(n . l / |l|, 0) * base, alpha base's, with n
 * unit 0's texel decoded (2 c - 1), l the primary colour decoded, base unit 1's texel
 * (common/ref/scene.hpp, Shading::bump_diffuse). Units 0 and 1 must be set. */
void gt_ref_scene_bump_shader(gt_ref_scene *scene, int on);
/* glLoadMatrixd(modelview) between primitives: the primitives added from now on (two objects,
 * each with its own modelview, in one scene). */
void gt_ref_scene_modelview(gt_ref_scene *scene, const double modelview[16]);
/* glMatrixMode(GL_PROJECTION), glLoadMatrixd(projection) between primitives (two cameras, each
 * drawing one half of the image); the modelview stays. */
void gt_ref_scene_projection(gt_ref_scene *scene, const double projection[16]);
/* The primitives added from now on: GL computed their object positions itself, in float (a
 * vertex shader that displaces them), and each of x, y, z may be off by error (object units)
 * from the position given. Carried through the projection at each vertex into the window
 * distance a vertex may move beyond snapping, which widens coverage and attribute latitude as
 * snapping does (raster.hpp). */
void gt_ref_scene_position_latitude(gt_ref_scene *scene, double error);
/* 1: texcoords and colors interpolated affinely in screen space (the perspective demo). */
void gt_ref_scene_affine(gt_ref_scene *scene, int affine);
void gt_ref_scene_triangle(gt_ref_scene *scene, const gt_ref_vertex v[3]);
void gt_ref_scene_quad(gt_ref_scene *scene, const gt_ref_vertex v[4]);
/* Every pixel of the image now expects the scene; frees scene. */
void gt_ref_scene_end(gt_ref_scene *scene);

/* The fixed-function matrix calls, for building the matrices a demo loads with glLoadMatrixd
 * and hands to gt_ref_scene_begin, so GL and the reference share them. Each multiplies m on
 * the right, as the GL call does to the current matrix. */
void gt_ref_matrix_identity(double m[16]);
void gt_ref_matrix_frustum(double m[16], double left, double right, double bottom, double top,
                           double near_plane, double far_plane);
void gt_ref_matrix_ortho(double m[16], double left, double right, double bottom, double top,
                         double near_plane, double far_plane);
void gt_ref_matrix_translate(double m[16], double x, double y, double z);
void gt_ref_matrix_rotate(double m[16], double degrees, double x, double y, double z);
void gt_ref_matrix_scale(double m[16], double x, double y, double z);
/* m = m n (glMultMatrixd), and out = m v (a point through a matrix, as GL transforms it). */
void gt_ref_matrix_multiply(double m[16], const double n[16]);
void gt_ref_matrix_transform(const double m[16], const double v[4], double out[4]);

/* GL_SPHERE_MAP's (s, t) for an eye-space position and unit normal (the slide's formula). */
void gt_ref_sphere_map(const double eye_position[3], const double eye_normal[3], double st[2]);

/* The program shaders/procedural.vert + procedural.frag on a quad filling the viewport,
 * texcoords (s0, t0) at its bottom-left corner and (s1, t1) at its top-right: Perlin noise
 * and a pattern of it (textures/perlin.h has the formulas), evaluated exactly at each pixel's
 * centre, with the latitude of GLSL's float rules (1 part in 10^5 per operation, propagated
 * through the noise's slope: common/ref/procedural.hpp). Alpha 1. */
typedef struct gt_ref_procedural {
    int pattern; /* 0 marble, 1 wood, 2 clouds (the uniform "pattern") */
    int octaves;
    double scale, z;                             /* p = (s scale, t scale, z) */
    const unsigned char *permutation, *gradient; /* the lattice: 256 entries each */
    float from[3], to[3];                        /* the pattern's two colours */
} gt_ref_procedural;
void gt_expect_procedural_quad(gt_expect *expect, const gt_ref_procedural *program, double s0,
                               double t0, double s1, double t1);

/* ---- Values GL computes per vertex in float: lighting and texture coordinate generation ----
 * Each function returns the exact value and how far GL's float arithmetic may be from it
 * (common/ref/lighting.hpp, texgen.hpp state the model). gt_ref_vertex_light and
 * gt_ref_vertex_texgen store it in the vertex, and the scene takes the largest over a
 * primitive's vertices; or hand it to the scene with gt_ref_scene_color_latitude /
 * gt_ref_scene_texcoord_latitude before the primitive. */

/* The primitives added from now on: their vertex colours may be off by error[c] ([0, 1] units,
 * per channel), their unit's texture coordinates by error (each of s, t, r, q). An infinite
 * texcoord error says GL's coordinates are unspecified (the sphere map's singular direction):
 * any value is accepted on those primitives. */
void gt_ref_scene_color_latitude(gt_ref_scene *scene, const double error[4]);
void gt_ref_scene_texcoord_latitude(gt_ref_scene *scene, int unit, double error);

/* GL_LIGHTi and the material, as glLight / glMaterial / glLightModel set them. */
typedef struct gt_ref_light {
    double position[4]; /* eye coordinates as stored: set with gt_ref_light_position */
    double position_error[4];
    float ambient[4], diffuse[4], specular[4];
    float constant_attenuation, linear_attenuation, quadratic_attenuation;
} gt_ref_light;

typedef struct gt_ref_lighting {
    gt_ref_light lights[2];
    int light_count; /* lights[0 .. light_count) are enabled */
    float emission[4], ambient[4], diffuse[4], specular[4], shininess; /* GL_FRONT material */
    float model_ambient[4];                                            /* GL_LIGHT_MODEL_AMBIENT */
    int local_viewer;   /* GL_LIGHT_MODEL_LOCAL_VIEWER */
    int color_material; /* glColorMaterial's mode if GL_COLOR_MATERIAL is enabled, else 0 */
    int normalize;      /* GL_NORMALIZE */
} gt_ref_lighting;

/* GL's initial state, with GL_LIGHT0 (white, at (0, 0, 1, 0)) enabled. */
gt_ref_lighting gt_ref_lighting_defaults(void);
/* glLightfv(GL_POSITION, position) with modelview current: stores M p, as GL does. */
void gt_ref_light_position(gt_ref_light *light, const double position[4],
                           const double modelview[16]);
/* The lit colour of a vertex (GL 2.1 section 2.14.1, clamped to [0, 1]): glNormal normal and
 * glVertex position under modelview, glColor color (for GL_COLOR_MATERIAL). error: per channel,
 * how far GL's float arithmetic may be from rgba. */
void gt_ref_light_vertex(gt_expect *expect, const gt_ref_lighting *lighting,
                         const double modelview[16], const double position[4],
                         const double normal[3], const double color[4], double rgba[4],
                         double error[4]);
/* The same for a scene vertex at v->position: its colour and colour latitude. */
void gt_ref_vertex_light(gt_expect *expect, const gt_ref_lighting *lighting,
                         const double modelview[16], const double normal[3],
                         const double color[4], gt_ref_vertex *v);

/* glTexGen state of a unit: coordinates 0..3 are GL_S..GL_Q. */
typedef struct gt_ref_texgen {
    int enabled[4]; /* glEnable(GL_TEXTURE_GEN_S + k) */
    int mode[4];    /* GL_TEXTURE_GEN_MODE */
    double object_plane[4][4];
    double eye_plane[4][4]; /* as stored: set with gt_ref_texgen_eye_plane */
    double eye_plane_error[4][4];
} gt_ref_texgen;

/* GL's initial state: nothing enabled, GL_EYE_LINEAR, planes (1 0 0 0), (0 1 0 0), 0, 0. */
gt_ref_texgen gt_ref_texgen_defaults(void);
/* glTexGendv(coord, GL_EYE_PLANE, plane) with modelview current at that call: GL stores
 * p M^-1, fixed from then on (the classic pitfall: the modelview at glTexGen time counts). */
void gt_ref_texgen_eye_plane(gt_ref_texgen *texgen, int coord, const double plane[4],
                             const double modelview[16]);
/* The texture coordinates of one vertex (GL 2.1 section 2.12.4, then the texture matrix,
 * NULL for identity): glVertex position, glNormal normal (GL_NORMALIZE if normalize), glTexCoord
 * current. Returns the largest error over the four coordinates (infinite where GL's result is
 * unspecified; out is finite there). */
double gt_ref_texgen_vertex(gt_expect *expect, const gt_ref_texgen *texgen,
                            const double modelview[16], const double texture_matrix[16],
                            const double position[4], const double normal[3], int normalize,
                            const double current[4], double out[4]);
/* The same for a scene vertex at v->position: unit's texcoord (the current one being
 * v->texcoord[unit]) and its latitude. */
void gt_ref_vertex_texgen(gt_expect *expect, const gt_ref_texgen *texgen,
                          const double modelview[16], const double texture_matrix[16],
                          const double normal[3], int normalize, int unit, gt_ref_vertex *v);

#ifdef __cplusplus
}
#endif
#endif

/* ==== Blending, alpha test and glDrawPixels (sprites, billboards, particles) ==== */
/* common/ref/blend.hpp derives the latitude: fixed-point source and destination (GL 2.1
 * 4.1.8), 8-bit blend arithmetic, the alpha test's roundings (4.1.4), GL_BYTE's two
 * conversion rules (GL 2.1 table 2.9, GL 4.2 2.3.5.1) and zoomed pixel rectangles (3.6.5). */
#ifndef GT_REF_BLEND_H
#define GT_REF_BLEND_H
#ifdef __cplusplus
extern "C" {
#endif

/* glEnable(GL_BLEND) + glBlendFunc and glEnable(GL_ALPHA_TEST) + glAlphaFunc, GL's initial
 * state from gt_ref_fragment_ops_defaults(). */
typedef struct gt_ref_fragment_ops {
    int blend;                  /* glEnable(GL_BLEND) */
    int src_factor, dst_factor; /* glBlendFunc (GL_FUNC_ADD) */
    int alpha_test;             /* glEnable(GL_ALPHA_TEST) */
    int alpha_func;             /* glAlphaFunc(func, ref) */
    float alpha_ref;
    int write_alpha; /* glColorMask's alpha: 0 keeps the destination's alpha */
    int depth_test;  /* glEnable(GL_DEPTH_TEST): the canvas has a depth buffer cleared to 1 */
    int depth_func;  /* glDepthFunc */
    int depth_mask;  /* glDepthMask */
} gt_ref_fragment_ops;
gt_ref_fragment_ops gt_ref_fragment_ops_defaults(void);

/* A canvas: the clear colour, then layers drawn in order, each through its fragment ops. */
typedef struct gt_ref_canvas gt_ref_canvas;
gt_ref_canvas *gt_ref_canvas_begin(gt_expect *expect, const float clear_color[4]);
/* glDrawPixels(width, height, GL_RGBA, type, pixels) with the raster position at window
 * (x, y), glPixelZoom(zoom_x, zoom_y) (> 0), GL_UNPACK_ROW_LENGTH row_length (0: width),
 * GL_UNPACK_SKIP_PIXELS / _ROWS; type GL_BYTE or GL_UNSIGNED_BYTE. */
void gt_ref_canvas_draw_pixels(gt_ref_canvas *canvas, double x, double y, double zoom_x,
                               double zoom_y, int width, int height, int type, const void *pixels,
                               int row_length, int skip_pixels, int skip_rows,
                               const gt_ref_fragment_ops *ops);
/* glBegin(GL_QUADS) with one quad through projection * modelview, unit 0 textured with
 * texture, sampler and env (GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD; all three
 * NULL: untextured), perspective-correct, vertices in front of the near plane. */
void gt_ref_canvas_quad(gt_ref_canvas *canvas, const double projection[16],
                        const double modelview[16], const gt_ref_vertex v[4],
                        const gt_ref_texture *texture, const gt_ref_sampler *sampler,
                        const gt_ref_texenv *env, const gt_ref_fragment_ops *ops);
/* Every pixel of the image now expects the canvas; frees canvas. */
void gt_ref_canvas_end(gt_ref_canvas *canvas);

#ifdef __cplusplus
}
#endif
#endif /* GT_REF_BLEND_H */
