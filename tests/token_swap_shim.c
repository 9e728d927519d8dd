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
