/* LD_PRELOAD shim for the token-change test: replaces one GL token by another in the
 * glTexParameter calls a demo makes, so the demo's GL state changes by exactly one token while
 * its reference() does not. GT_SWAP="CLASS FROM TO" (hex tokens), CLASS one of WRAP (WRAP_S,
 * _T, _R), MAG (MAG_FILTER), MIN (MIN_FILTER). At exit the number of calls changed is written
 * to the file GT_SWAP_LOG, so a test can tell "not caught" from "token never used". */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char swap_class[8];
static unsigned from_token, to_token;
static long swaps;

__attribute__((constructor)) static void read_swap(void) {
    const char *spec = getenv("GT_SWAP");
    if (!spec || sscanf(spec, "%7s %x %x", swap_class, &from_token, &to_token) != 3) {
        fprintf(stderr, "token_swap_shim: GT_SWAP must be \"CLASS FROM TO\", got '%s'\n",
                spec ? spec : "(unset)");
        exit(3);
    }
}

__attribute__((destructor)) static void write_log(void) {
    const char *path = getenv("GT_SWAP_LOG");
    FILE *f = path ? fopen(path, "w") : NULL;
    if (f) {
        fprintf(f, "%ld\n", swaps);
        fclose(f);
    }
}

static int applies(GLenum pname) {
    if (!strcmp(swap_class, "WRAP"))
        return pname == GL_TEXTURE_WRAP_S || pname == GL_TEXTURE_WRAP_T ||
               pname == GL_TEXTURE_WRAP_R;
    if (!strcmp(swap_class, "MAG")) return pname == GL_TEXTURE_MAG_FILTER;
    if (!strcmp(swap_class, "MIN")) return pname == GL_TEXTURE_MIN_FILTER;
    return 0;
}

void glTexParameteri(GLenum target, GLenum pname, GLint param) {
    static void (*real)(GLenum, GLenum, GLint);
    if (!real) *(void **)&real = dlsym(RTLD_NEXT, "glTexParameteri"); /* POSIX idiom */
    if (applies(pname) && (unsigned)param == from_token) {
        param = (GLint)to_token;
        ++swaps;
    }
    real(target, pname, param);
}

void glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
    static void (*real)(GLenum, GLenum, GLfloat);
    if (!real) *(void **)&real = dlsym(RTLD_NEXT, "glTexParameterf");
    if (applies(pname) && (unsigned)param == from_token) {
        param = (GLfloat)to_token;
        ++swaps;
    }
    real(target, pname, param);
}

/* ---- Texture environment, texgen, blending, depth, units and enables (token_classes.h) ----
 * Classes ENVMODE, CRGB, CALPHA, SOURCE, ORGB, OALPHA (glTexEnv), GENMODE (glTexGen), BLENDS,
 * BLENDD (glBlendFunc's source and destination factor), DEPTH (glDepthFunc), UNIT
 * (glActiveTexture's unit), MTCOORD (glMultiTexCoord2f's unit: a class of its own, since
 * renaming a unit in every call at once changes nothing), TARGET and COORD (glEnable of a texture target,
 * of a texgen coordinate). */
#include "token_classes.h"

/* The token to pass instead of value in class cls: changed (and counted) only for the class
 * GT_SWAP names and its FROM token. */
static unsigned swapped(const char *cls, unsigned value) {
    if (!cls || strcmp(swap_class, cls) || value != from_token) return value;
    ++swaps;
    return to_token;
}

#define REAL_CALL(name, result, params) \
    static result(*real) params; \
    if (!real) *(void **)&real = dlsym(RTLD_NEXT, name) /* POSIX idiom */

void glTexEnvi(GLenum target, GLenum pname, GLint param) {
    REAL_CALL("glTexEnvi", void, (GLenum, GLenum, GLint));
    if (target == GL_TEXTURE_ENV) param = (GLint)swapped(texenv_class(pname), (unsigned)param);
    real(target, pname, param);
}
void glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
    REAL_CALL("glTexEnvf", void, (GLenum, GLenum, GLfloat));
    if (target == GL_TEXTURE_ENV)
        param = (GLfloat)swapped(texenv_class(pname), (unsigned)param);
    real(target, pname, param);
}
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
void glEnable(GLenum cap) {
    REAL_CALL("glEnable", void, (GLenum));
    real(swapped(enable_class(cap), cap));
}
