/* LD_PRELOAD shim for the token-change test: records, without changing anything, every
 * (CLASS, token) a demo passes in the calls token_swap_shim.c can change, so
 * token_swap_test.sh tries only the swaps whose token the demo uses (a swap of an unused token
 * changes nothing and costs a full run). At exit the pairs go to the file GT_RECORD_LOG, one
 * "CLASS 0xTOKEN" a line, after a line "CLASSES ..." naming every class it knows: a class it
 * does not know is always tried. */
#define _GNU_SOURCE
#include "token_classes.h"

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

#define MAX_SEEN 512
static struct {
    const char *cls;
    unsigned token;
} seen[MAX_SEEN];
static int seen_count;

static void record(const char *cls, unsigned token) {
    if (!cls) return;
    for (int k = 0; k < seen_count; ++k)
        if (seen[k].token == token && !strcmp(seen[k].cls, cls)) return;
    if (seen_count < MAX_SEEN) {
        seen[seen_count].cls = cls;
        seen[seen_count].token = token;
        ++seen_count;
    }
}

__attribute__((destructor)) static void write_log(void) {
    const char *path = getenv("GT_RECORD_LOG");
    FILE *f = path ? fopen(path, "w") : NULL;
    if (!f) return;
    fprintf(f, "CLASSES WRAP CUBEWRAP MAG MIN ENVMODE CRGB CALPHA SOURCE ORGB OALPHA GENMODE "
               "BLENDS BLENDD "
               "DEPTH UNIT MTCOORD TARGET COORD AFUNC DMASK PXTYPE ZOOM ZOOMFRAC CAP PSPRITE\n");
    for (int k = 0; k < seen_count; ++k)
        fprintf(f, "%s 0x%X\n", seen[k].cls, seen[k].token);
    fclose(f);
}

#define REAL(name, result, params)                                                                 \
    static result(*real) params;                                                                   \
    if (!real) *(void **)&real = dlsym(RTLD_NEXT, name) /* POSIX idiom */

/* Wrap modes of cube maps are their own class, CUBEWRAP (token_swap_test.sh says why). */
static const char *parameter_class(GLenum target, GLenum pname) {
    if (pname == GL_TEXTURE_WRAP_S || pname == GL_TEXTURE_WRAP_T || pname == GL_TEXTURE_WRAP_R)
        return target == GL_TEXTURE_CUBE_MAP ? "CUBEWRAP" : "WRAP";
    if (pname == GL_TEXTURE_MAG_FILTER) return "MAG";
    if (pname == GL_TEXTURE_MIN_FILTER) return "MIN";
    return NULL;
}

void glTexParameteri(GLenum target, GLenum pname, GLint param) {
    REAL("glTexParameteri", void, (GLenum, GLenum, GLint));
    record(parameter_class(target, pname), (unsigned)param);
    real(target, pname, param);
}
void glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
    REAL("glTexParameterf", void, (GLenum, GLenum, GLfloat));
    /* Only a token converts to unsigned (a negative LOD bias would be undefined behaviour). */
    const char *cls = parameter_class(target, pname);
    if (cls) record(cls, (unsigned)param);
    real(target, pname, param);
}
void glTexEnvi(GLenum target, GLenum pname, GLint param) {
    REAL("glTexEnvi", void, (GLenum, GLenum, GLint));
    record(texenv_target_class(target, pname), (unsigned)param);
    real(target, pname, param);
}
void glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
    REAL("glTexEnvf", void, (GLenum, GLenum, GLfloat));
    const char *cls = texenv_target_class(target, pname);
    if (cls) record(cls, (unsigned)param);
    real(target, pname, param);
}
void glTexGeni(GLenum coord, GLenum pname, GLint param) {
    REAL("glTexGeni", void, (GLenum, GLenum, GLint));
    if (pname == GL_TEXTURE_GEN_MODE) record("GENMODE", (unsigned)param);
    real(coord, pname, param);
}
void glBlendFunc(GLenum sfactor, GLenum dfactor) {
    REAL("glBlendFunc", void, (GLenum, GLenum));
    record("BLENDS", sfactor);
    record("BLENDD", dfactor);
    real(sfactor, dfactor);
}
void glDepthFunc(GLenum func) {
    REAL("glDepthFunc", void, (GLenum));
    record("DEPTH", func);
    real(func);
}
void glActiveTexture(GLenum unit) {
    REAL("glActiveTexture", void, (GLenum));
    record("UNIT", unit);
    real(unit);
}
void glActiveTextureARB(GLenum unit) {
    REAL("glActiveTextureARB", void, (GLenum));
    record("UNIT", unit);
    real(unit);
}
void glMultiTexCoord2f(GLenum unit, GLfloat s, GLfloat t) {
    REAL("glMultiTexCoord2f", void, (GLenum, GLfloat, GLfloat));
    record("MTCOORD", unit);
    real(unit, s, t);
}
void glMultiTexCoord2fARB(GLenum unit, GLfloat s, GLfloat t) {
    REAL("glMultiTexCoord2fARB", void, (GLenum, GLfloat, GLfloat));
    record("MTCOORD", unit);
    real(unit, s, t);
}
void glEnable(GLenum cap) {
    REAL("glEnable", void, (GLenum));
    record(enable_class(cap), cap);
    if (toggled_cap(cap)) record("CAP", cap);
    real(cap);
}
void glDisable(GLenum cap) {
    REAL("glDisable", void, (GLenum));
    if (toggled_cap(cap)) record("CAP", cap);
    real(cap);
}
void glAlphaFunc(GLenum func, GLclampf ref) {
    REAL("glAlphaFunc", void, (GLenum, GLclampf));
    record("AFUNC", func);
    real(func, ref);
}
void glDepthMask(GLboolean flag) {
    REAL("glDepthMask", void, (GLboolean));
    record("DMASK", flag);
    real(flag);
}
void glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const void *pixels) {
    REAL("glDrawPixels", void, (GLsizei, GLsizei, GLenum, GLenum, const void *));
    record("PXTYPE", type);
    real(width, height, format, type, pixels);
}
void glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
    REAL("glPixelZoom", void, (GLfloat, GLfloat));
    record(zoom_class(xfactor), (unsigned)xfactor);
    record(zoom_class(yfactor), (unsigned)yfactor);
    real(xfactor, yfactor);
}
