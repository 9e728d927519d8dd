/* C API of the software reference (common/ref, C++17 + GLM), for the demos' reference().
 *
 * Coordinates follow GL: pixel (x, y) counts from the bottom-left; s, t are texture
 * coordinates; lambda is the level of detail (log2 of texels per pixel). The texture
 * environment is GL_REPLACE: the sampled texel is the fragment color. */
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

typedef struct gt_ref_sampler {
    int wrap_s, wrap_t;    /* GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP, _TO_EDGE, _TO_BORDER */
    int min_filter;        /* GL_NEAREST or GL_LINEAR (mipmapped filters come later) */
    int mag_filter;        /* GL_NEAREST or GL_LINEAR */
    float border_color[4]; /* GL_TEXTURE_BORDER_COLOR */
} gt_ref_sampler;

int gt_expect_width(const gt_expect *expect);
int gt_expect_height(const gt_expect *expect);

/* Pixel (x, y) shows texture at (s, t) with level of detail lambda: records the ideal color
 * and the interval any conforming implementation may produce there. */
void gt_expect_texture_2d(gt_expect *expect, int x, int y, const gt_ref_texture *texture,
                          const gt_ref_sampler *sampler, double s, double t, double lambda);

/* A quad that fills the viewport, texcoords (s0, t0) at its bottom-left corner and (s1, t1)
 * at its top-right, linear across (an orthographic quad: GL interpolates them affinely).
 * Pixel (x, y) samples at its center: s = s0 + (x + 1/2) / W * (s1 - s0), t likewise, with
 * lambda = log2(rho), rho = max(|ds/dx| * w, |dt/dy| * h) (GL 2.1 eq. 3.17 for this map). */
void gt_expect_fullscreen_quad(gt_expect *expect, const gt_ref_texture *texture,
                               const gt_ref_sampler *sampler, double s0, double t0, double s1,
                               double t1);

/* Pixel (x, y) is a plain color (clear color, untextured geometry): exact. */
void gt_expect_color(gt_expect *expect, int x, int y, const float rgba[4]);

#ifdef __cplusplus
}
#endif
#endif
