/* The token classes of the texture-environment, texgen, blending, alpha and depth test, unit,
 * enable, pixel-rectangle and point-sprite calls, shared by token_swap_shim.c (which swaps one
 * token of a class) and token_record_shim.c (which records the tokens a demo passes, so the test
 * tries only those). A class names the calls and parameters whose token it changes; swap_allowed()
 * keeps a swap from giving a GL error instead of a different state (SPHERE_MAP exists for s and t
 * only), since an error is not what the check is about. */
#ifndef GT_TOKEN_CLASSES_H
#define GT_TOKEN_CLASSES_H

#include <GL/gl.h>
#include <GL/glext.h>
#include <string.h>

/* glTexEnv pname -> class, or NULL. */
static inline const char *texenv_class(GLenum pname) {
    switch (pname) {
    case GL_TEXTURE_ENV_MODE:
        return "ENVMODE";
    case GL_COMBINE_RGB:
        return "CRGB";
    case GL_COMBINE_ALPHA:
        return "CALPHA";
    case GL_SOURCE0_RGB:
    case GL_SOURCE1_RGB:
    case GL_SOURCE2_RGB:
    case GL_SOURCE0_ALPHA:
    case GL_SOURCE1_ALPHA:
    case GL_SOURCE2_ALPHA:
        return "SOURCE";
    case GL_OPERAND0_RGB:
    case GL_OPERAND1_RGB:
    case GL_OPERAND2_RGB:
        return "ORGB";
    case GL_OPERAND0_ALPHA:
    case GL_OPERAND1_ALPHA:
    case GL_OPERAND2_ALPHA:
        return "OALPHA";
    default:
        return NULL;
    }
}

/* glEnable cap -> class, or NULL: the texture targets and the texgen coordinates. */
static inline const char *enable_class(GLenum cap) {
    switch (cap) {
    case GL_TEXTURE_1D:
    case GL_TEXTURE_2D:
    case GL_TEXTURE_3D:
    case GL_TEXTURE_CUBE_MAP:
        return "TARGET";
    case GL_TEXTURE_GEN_S:
    case GL_TEXTURE_GEN_T:
    case GL_TEXTURE_GEN_R:
    case GL_TEXTURE_GEN_Q:
        return "COORD";
    default:
        return NULL;
    }
}

/* glTexEnv target and pname -> class, or NULL: the texture environment's (above) and the point
 * sprite's GL_COORD_REPLACE (PSPRITE, GL_FALSE or GL_TRUE). */
static inline const char *texenv_target_class(GLenum target, GLenum pname) {
    if (target == GL_TEXTURE_ENV) return texenv_class(pname);
    if (target == GL_POINT_SPRITE && pname == GL_COORD_REPLACE) return "PSPRITE";
    return NULL;
}

/* glEnable and glDisable caps of the fragment operations and point sprites: class CAP, whose
 * swap turns glEnable(FROM) into glDisable(FROM) and glDisable(FROM) into glEnable(FROM). */
static inline int toggled_cap(GLenum cap) {
    return cap == GL_BLEND || cap == GL_ALPHA_TEST || cap == GL_DEPTH_TEST ||
           cap == GL_POINT_SPRITE;
}

/* glPixelZoom factors are class ZOOM, recorded as the whole numbers they are (the demos zoom by
 * whole factors: every zoomed pixel edge on a pixel edge); a fraction or a factor below 1 is
 * recorded as ZOOMFRAC, which the test reports as uncovered. */
static inline const char *zoom_class(GLfloat factor) {
    return factor >= 1 && factor <= 65536 && factor == (GLfloat)(unsigned)factor ? "ZOOM"
                                                                                 : "ZOOMFRAC";
}

/* A texgen mode valid for the coordinate (GL 2.1 section 2.12.4). */
static inline int texgen_mode_allowed(GLenum coord, unsigned mode) {
    if (mode == GL_SPHERE_MAP) return coord == GL_S || coord == GL_T;
    if (mode == GL_REFLECTION_MAP || mode == GL_NORMAL_MAP) return coord != GL_Q;
    return 1;
}

#endif
