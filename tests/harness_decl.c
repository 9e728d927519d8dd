/* A demo declared in C as demos are, with GT_OPTIONS: the harness test checks its count. */
#include "gt_demo.h"

static const gt_choice filters[] = {{"nearest", 0x2600}, {"linear", 0x2601}, {"x", 1}};
static const double biases[] = {0.0, 1.0};
static const gt_option options[] = {
    {"filter", 'f', "GL_TEXTURE_MIN_FILTER", GT_TOKENS(filters)},
    {"bias", 'b', "GL_TEXTURE_LOD_BIAS", GT_NUMBER(-1, 1, 0.5, biases)}};
const gt_demo harness_test_declared = {
    .name = "declared", GT_OPTIONS(options), .width = 4, .height = 4};
