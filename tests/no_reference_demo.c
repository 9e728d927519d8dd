/* A demo still being written: it draws but declares no reference(). The harness must say so
 * for each variant, exit 1, and point at no diff or mask file (none can exist). */
#include "gt_demo.h"

#include <GL/gl.h>

static const gt_choice colors[] = {{"red", 0}, {"green", 1}};
static const gt_option options[] = {{"color", 'c', "glClearColor", GT_TOKENS(colors)}};

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    glClearColor(opt[0].gl == 0, opt[0].gl == 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
}

GT_DEMO(.name = "no_reference_demo", .title = "A demo without reference()", GT_OPTIONS(options),
        .width = 16, .height = 16, .draw = draw)
