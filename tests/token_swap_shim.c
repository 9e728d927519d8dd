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

/* ==== Fragment operations and pixel rectangles (sprites, billboards, particles) ==== */
/* More classes, same GT_SWAP="CLASS FROM TO": PRIM (glBegin's mode, at the end), BSRC, BDST
 * (glBlendFunc), AFUNC (glAlphaFunc's func), DFUNC (glDepthFunc), DMASK (glDepthMask, FROM 0 or 1),
 * PXTYPE (glDrawPixels' type), ZOOM (a glPixelZoom argument equal to FROM, decimal values),
 * CAP (glEnable(FROM) becomes glDisable and glDisable(FROM) glEnable; TO is ignored),
 * PSPRITE (glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, FROM)). With GT_SWAP_SEEN set, every
 * (class, value) these calls pass is written there at exit, one "CLASS VALUE" a line, so the
 * test swaps only what a demo uses. */
#include <GL/glext.h>

static double from_value, to_value;
static struct {
    char cls[16];
    double value;
} seen[256];
static int seen_count;

__attribute__((constructor)) static void read_value_swap(void) {
    const char *spec = getenv("GT_SWAP");
    char cls[16];
    char from[32], to[32];
    if (spec && sscanf(spec, "%15s %31s %31s", cls, from, to) == 3)
        from_value = strtod(from, NULL), to_value = strtod(to, NULL); /* "0x0302" or "8" */
}

static void note(const char *cls, double value) {
    if (!getenv("GT_SWAP_SEEN")) return;
    for (int k = 0; k < seen_count; ++k)
        if (!strcmp(seen[k].cls, cls) && seen[k].value == value) return;
    if (seen_count == (int)(sizeof seen / sizeof seen[0])) return;
    snprintf(seen[seen_count].cls, sizeof seen[0].cls, "%s", cls);
    seen[seen_count++].value = value;
}

__attribute__((destructor)) static void write_seen(void) {
    const char *path = getenv("GT_SWAP_SEEN");
    FILE *f = path ? fopen(path, "w") : NULL;
    if (!f) return;
    for (int k = 0; k < seen_count; ++k) /* tokens in hex, as the test passes them back */
        if (!strcmp(seen[k].cls, "ZOOM"))
            fprintf(f, "%s %g\n", seen[k].cls, seen[k].value);
        else
            fprintf(f, "%s 0x%04X\n", seen[k].cls, (unsigned)seen[k].value);
    fclose(f);
}

static unsigned swapped(const char *cls, unsigned token) {
    note(cls, token);
    if (strcmp(swap_class, cls) || token != from_token) return token;
    ++swaps;
    return to_token;
}

#define REAL(name, args) \
    static void(*real) args; \
    if (!real) *(void **)&real = dlsym(RTLD_NEXT, name)

void glBlendFunc(GLenum sfactor, GLenum dfactor) {
    REAL("glBlendFunc", (GLenum, GLenum));
    real(swapped("BSRC", sfactor), swapped("BDST", dfactor));
}

void glAlphaFunc(GLenum func, GLclampf ref) {
    REAL("glAlphaFunc", (GLenum, GLclampf));
    real(swapped("AFUNC", func), ref);
}

void glDepthFunc(GLenum func) {
    REAL("glDepthFunc", (GLenum));
    real(swapped("DFUNC", func));
}

void glDepthMask(GLboolean flag) {
    REAL("glDepthMask", (GLboolean));
    real((GLboolean)swapped("DMASK", flag));
}

void glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const void *pixels) {
    REAL("glDrawPixels", (GLsizei, GLsizei, GLenum, GLenum, const void *));
    real(width, height, format, swapped("PXTYPE", type), pixels);
}

static GLfloat zoom_swapped(GLfloat z) {
    note("ZOOM", z);
    if (strcmp(swap_class, "ZOOM") || z != (GLfloat)from_value) return z;
    ++swaps;
    return (GLfloat)to_value;
}

void glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
    REAL("glPixelZoom", (GLfloat, GLfloat));
    real(zoom_swapped(xfactor), zoom_swapped(yfactor));
}

static int cap_swapped(GLenum cap) { /* only the caps of these demos */
    if (cap != GL_BLEND && cap != GL_ALPHA_TEST && cap != GL_DEPTH_TEST && cap != GL_POINT_SPRITE)
        return 0;
    note("CAP", cap);
    if (strcmp(swap_class, "CAP") || cap != from_token) return 0;
    ++swaps;
    return 1;
}

void glEnable(GLenum cap) {
    REAL("glEnable", (GLenum));
    static void (*off)(GLenum);
    if (!off) *(void **)&off = dlsym(RTLD_NEXT, "glDisable");
    (cap_swapped(cap) ? off : real)(cap);
}

void glDisable(GLenum cap) {
    REAL("glDisable", (GLenum));
    static void (*on)(GLenum);
    if (!on) *(void **)&on = dlsym(RTLD_NEXT, "glEnable");
    (cap_swapped(cap) ? on : real)(cap);
}

void glTexEnvi(GLenum target, GLenum pname, GLint param) {
    REAL("glTexEnvi", (GLenum, GLenum, GLint));
    if (target == GL_POINT_SPRITE && pname == GL_COORD_REPLACE)
        param = (GLint)swapped("PSPRITE", (unsigned)param);
    real(target, pname, param);
}

/* PRIM: glBegin's primitive mode. */
void glBegin(GLenum mode) {
    REAL("glBegin", (GLenum));
    real(swapped("PRIM", mode));
}
