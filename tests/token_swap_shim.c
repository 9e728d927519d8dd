/* LD_PRELOAD shim for the token-change test: replaces one GL token by another in the calls a
 * demo makes, so the demo's GL state changes by exactly one token while its reference() does
 * not. GT_SWAP="CLASS FROM TO" (hex tokens) with CLASS one of
 *   WRAP (glTexParameter WRAP_S, _T, _R), MAG (MAG_FILTER), MIN (MIN_FILTER),
 *   ENV (glTexEnv GL_TEXTURE_ENV_MODE), HINT (glHint's mode),
 *   GLU_IFMT, GLU_FORMAT, GLU_TYPE (gluBuild2DMipmaps' internal format, format, type),
 *   TEX_IFMT, TEX_FORMAT, TEX_TYPE (glTexImage2D's and glTexImage3D's; GLU's own uploads go
 *   through them too),
 *   ENABLE (glEnable/glDisable of a texture target), PRIM (glBegin), MATRIX (glMatrixMode);
 * or GT_SWAP="LOG": change nothing, record which tokens of each class the demo passes in
 * which frame (the number of glReadPixels calls before the call: the harness reads every
 * variant back once, so frame k is variant k; init() counts as frame 0).
 * At exit the file GT_SWAP_LOG receives the number of calls changed (or, for LOG, one
 * "CLASS TOKEN FRAME" line per token and frame), so a test can tell "not caught" from "never
 * used", and try a token only in the variants that pass it. */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <GL/glu.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char swap_class[16];
static unsigned from_token, to_token;
static int logging;
static long swaps, frame;
static struct {
    const char *cls;
    unsigned token;
    long frame;
} seen[4096];
static int seen_count;

__attribute__((constructor)) static void read_swap(void) {
    const char *spec = getenv("GT_SWAP");
    if (spec && !strcmp(spec, "LOG")) {
        logging = 1;
        return;
    }
    if (!spec || sscanf(spec, "%15s %x %x", swap_class, &from_token, &to_token) != 3) {
        fprintf(stderr, "token_swap_shim: GT_SWAP must be \"CLASS FROM TO\" or LOG, got '%s'\n",
                spec ? spec : "(unset)");
        exit(3);
    }
}

__attribute__((destructor)) static void write_log(void) {
    const char *path = getenv("GT_SWAP_LOG");
    FILE *f = path ? fopen(path, "w") : NULL;
    if (!f) return;
    if (logging)
        for (int k = 0; k < seen_count; ++k)
            fprintf(f, "%s 0x%04X %ld\n", seen[k].cls, seen[k].token, seen[k].frame);
    else
        fprintf(f, "%ld\n", swaps);
    fclose(f);
}

/* The token a call of class cls passes to GL: recorded, or swapped if it is FROM. */
static unsigned token(const char *cls, unsigned value) {
    if (logging) {
        for (int k = 0; k < seen_count; ++k)
            if (seen[k].token == value && seen[k].frame == frame && !strcmp(seen[k].cls, cls))
                return value;
        if (seen_count == (int)(sizeof seen / sizeof seen[0])) {
            fprintf(stderr, "token_swap_shim: more than %d tokens and frames\n", seen_count);
            exit(3);
        }
        seen[seen_count].cls = cls, seen[seen_count].token = value;
        seen[seen_count++].frame = frame;
        return value;
    }
    if (strcmp(swap_class, cls) || value != from_token) return value;
    ++swaps;
    return to_token;
}

/* The real function behind name (the POSIX idiom for a function pointer from dlsym). */
#define REAL(type, name, args)                                                                     \
    static type(*real) args;                                                                       \
    if (!real) *(void **)&real = dlsym(RTLD_NEXT, name)

static const char *parameter_class(GLenum pname) {
    if (pname == GL_TEXTURE_WRAP_S || pname == GL_TEXTURE_WRAP_T || pname == GL_TEXTURE_WRAP_R)
        return "WRAP";
    if (pname == GL_TEXTURE_MAG_FILTER) return "MAG";
    if (pname == GL_TEXTURE_MIN_FILTER) return "MIN";
    return NULL;
}

void glTexParameteri(GLenum target, GLenum pname, GLint param) {
    REAL(void, "glTexParameteri", (GLenum, GLenum, GLint));
    const char *cls = parameter_class(pname);
    real(target, pname, cls ? (GLint)token(cls, (unsigned)param) : param);
}

void glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
    REAL(void, "glTexParameterf", (GLenum, GLenum, GLfloat));
    const char *cls = parameter_class(pname);
    real(target, pname, cls ? (GLfloat)token(cls, (unsigned)param) : param);
}

static unsigned swapped(const char *cls, unsigned value); /* the recorded classes, below */
static const char *texenv_target_class(GLenum target, GLenum pname);
static const char *enable_class(GLenum cap);
static int toggled(GLenum cap);

/* glTexEnv's mode is class ENV (logged per variant) and ENVMODE (recorded); its combine state
 * the recorded classes CRGB ... OALPHA. */
void glTexEnvi(GLenum target, GLenum pname, GLint param) {
    REAL(void, "glTexEnvi", (GLenum, GLenum, GLint));
    const int mode = target == GL_TEXTURE_ENV && pname == GL_TEXTURE_ENV_MODE;
    if (mode) param = (GLint)token("ENV", (unsigned)param);
    param = (GLint)swapped(texenv_target_class(target, pname), (unsigned)param);
    real(target, pname, param);
}

void glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
    REAL(void, "glTexEnvf", (GLenum, GLenum, GLfloat));
    const int mode = target == GL_TEXTURE_ENV && pname == GL_TEXTURE_ENV_MODE;
    if (mode) param = (GLfloat)token("ENV", (unsigned)param);
    /* Only a token goes through unsigned: GL_TEXTURE_LOD_BIAS's -1.0 would not survive it. */
    const char *cls = texenv_target_class(target, pname);
    if (cls) param = (GLfloat)swapped(cls, (unsigned)param);
    real(target, pname, param);
}

GLint gluBuild2DMipmaps(GLenum target, GLint internal_format, GLsizei width, GLsizei height,
                        GLenum format, GLenum type, const void *data) {
    REAL(GLint, "gluBuild2DMipmaps",
         (GLenum, GLint, GLsizei, GLsizei, GLenum, GLenum, const void *));
    return real(target, (GLint)token("GLU_IFMT", (unsigned)internal_format), width, height,
                token("GLU_FORMAT", format), token("GLU_TYPE", type), data);
}

void glTexImage2D(GLenum target, GLint level, GLint internal_format, GLsizei width, GLsizei height,
                  GLint border, GLenum format, GLenum type, const void *data) {
    REAL(void, "glTexImage2D",
         (GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, const void *));
    real(target, level, (GLint)token("TEX_IFMT", (unsigned)internal_format), width, height, border,
         token("TEX_FORMAT", format), token("TEX_TYPE", type), data);
}

/* glTexImage3D: the same classes as glTexImage2D (a 3D texture's format and type are the same
 * state; gluBuild3DMipmaps' uploads go through it too). */
void glTexImage3D(GLenum target, GLint level, GLint internal_format, GLsizei width, GLsizei height,
                  GLsizei depth, GLint border, GLenum format, GLenum type, const void *data) {
    REAL(void, "glTexImage3D",
         (GLenum, GLint, GLint, GLsizei, GLsizei, GLsizei, GLint, GLenum, GLenum, const void *));
    real(target, level, (GLint)token("TEX_IFMT", (unsigned)internal_format), width, height, depth,
         border, token("TEX_FORMAT", format), token("TEX_TYPE", type), data);
}

static int texture_target(GLenum cap) {
    return cap == GL_TEXTURE_1D || cap == GL_TEXTURE_2D || cap == GL_TEXTURE_3D ||
           cap == GL_TEXTURE_CUBE_MAP;
}

void glEnable(GLenum cap) {
    REAL(void, "glEnable", (GLenum));
    static void (*disable)(GLenum);
    if (!disable) *(void **)&disable = dlsym(RTLD_NEXT, "glDisable");
    if (texture_target(cap)) cap = token("ENABLE", cap);
    if (toggled(cap)) {
        disable(cap);
        return;
    }
    real(swapped(enable_class(cap), cap));
}

void glDisable(GLenum cap) {
    REAL(void, "glDisable", (GLenum));
    static void (*enable)(GLenum);
    if (!enable) *(void **)&enable = dlsym(RTLD_NEXT, "glEnable");
    if (toggled(cap)) {
        enable(cap);
        return;
    }
    real(texture_target(cap) ? token("ENABLE", cap) : cap);
}

void glHint(GLenum target, GLenum mode) {
    REAL(void, "glHint", (GLenum, GLenum));
    real(target, token("HINT", mode));
}

void glBegin(GLenum mode) {
    REAL(void, "glBegin", (GLenum));
    real(token("PRIM", mode));
}

void glMatrixMode(GLenum mode) {
    REAL(void, "glMatrixMode", (GLenum));
    real(token("MATRIX", mode));
}

void glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                  void *pixels) {
    REAL(void, "glReadPixels", (GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void *));
    real(x, y, width, height, format, type, pixels);
    ++frame; /* the variant is drawn: the next calls are the next variant's */
}

/* ---- Texture environment, texgen, fragment operations, units, enables, pixel rectangles and
 * point sprites (token_classes.h) ----
 * Classes ENVMODE, CRGB, CALPHA, SOURCE, ORGB, OALPHA (glTexEnv), GENMODE (glTexGen), BLENDS,
 * BLENDD (glBlendFunc's source and destination factor), DEPTH (glDepthFunc), UNIT
 * (glActiveTexture's unit), MTCOORD (glMultiTexCoord2f's unit: a class of its own, since
 * renaming a unit in every call at once changes nothing), TARGET and COORD (glEnable of a texture
 * target, of a texgen coordinate), AFUNC (glAlphaFunc's function), DMASK (glDepthMask, 0 or 1),
 * PXTYPE (glDrawPixels' type), ZOOM (a glPixelZoom factor equal to FROM, whole numbers in hex), CAP
 * (glEnable(FROM) becomes glDisable(FROM) and the reverse; TO is ignored) and PSPRITE
 * (glTexEnv(GL_POINT_SPRITE, GL_COORD_REPLACE)). */
#include "token_classes.h"

/* The token to pass instead of value in class cls: changed (and counted) only for the class
 * GT_SWAP names and its FROM token. In LOG mode recorded per frame like the classes above, so
 * the test can try a swap in one variant that passes the token before trying all. */
static unsigned swapped(const char *cls, unsigned value) {
    if (!cls) return value;
    if (logging) return token(cls, value);
    if (strcmp(swap_class, cls) || value != from_token) return value;
    ++swaps;
    return to_token;
}

#define REAL_CALL(name, result, params)                                                            \
    static result(*real) params;                                                                   \
    if (!real) *(void **)&real = dlsym(RTLD_NEXT, name) /* POSIX idiom */

void glTexGeni(GLenum coord, GLenum pname, GLint param) {
    REAL_CALL("glTexGeni", void, (GLenum, GLenum, GLint));
    if (pname == GL_TEXTURE_GEN_MODE && !strcmp(swap_class, "GENMODE") &&
        (unsigned)param == from_token && texgen_mode_allowed(coord, to_token))
        param = (GLint)swapped("GENMODE", (unsigned)param);
    real(coord, pname, param);
}
void glBlendFunc(GLenum sfactor, GLenum dfactor) {
    REAL_CALL("glBlendFunc", void, (GLenum, GLenum));
    real(swapped("BLENDS", sfactor), swapped("BLENDD", dfactor));
}
void glDepthFunc(GLenum func) {
    REAL_CALL("glDepthFunc", void, (GLenum));
    real(swapped("DEPTH", func));
}
void glActiveTexture(GLenum unit) {
    REAL_CALL("glActiveTexture", void, (GLenum));
    real(swapped("UNIT", unit));
}
void glActiveTextureARB(GLenum unit) {
    REAL_CALL("glActiveTextureARB", void, (GLenum));
    real(swapped("UNIT", unit));
}
void glMultiTexCoord2f(GLenum unit, GLfloat s, GLfloat t) {
    REAL_CALL("glMultiTexCoord2f", void, (GLenum, GLfloat, GLfloat));
    real(swapped("MTCOORD", unit), s, t);
}
void glMultiTexCoord2fARB(GLenum unit, GLfloat s, GLfloat t) {
    REAL_CALL("glMultiTexCoord2fARB", void, (GLenum, GLfloat, GLfloat));
    real(swapped("MTCOORD", unit), s, t);
}
/* CAP: the cap GT_SWAP names is toggled, wherever it is enabled or disabled. */
static int toggled(GLenum cap) {
    if (!toggled_cap(cap)) return 0;
    if (logging) return (int)token("CAP", cap) * 0;
    if (strcmp(swap_class, "CAP") || cap != from_token) return 0;
    ++swaps;
    return 1;
}
void glAlphaFunc(GLenum func, GLclampf ref) {
    REAL_CALL("glAlphaFunc", void, (GLenum, GLclampf));
    real(swapped("AFUNC", func), ref);
}
void glDepthMask(GLboolean flag) {
    REAL_CALL("glDepthMask", void, (GLboolean));
    real((GLboolean)swapped("DMASK", flag));
}
void glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const void *pixels) {
    REAL_CALL("glDrawPixels", void, (GLsizei, GLsizei, GLenum, GLenum, const void *));
    real(width, height, format, swapped("PXTYPE", type), pixels); /* BYTE <-> UNSIGNED_BYTE */
}
static GLfloat zoom_swapped(GLfloat factor) {
    if (strcmp(zoom_class(factor), "ZOOM")) return factor;
    return (GLfloat)swapped("ZOOM", (unsigned)factor);
}
void glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
    REAL_CALL("glPixelZoom", void, (GLfloat, GLfloat));
    real(zoom_swapped(xfactor), zoom_swapped(yfactor));
}
