// The option model every demo relies on: token and number options, their variants, --set,
// and the declaration rules (reserved keys, grids) that validate_demo enforces.
#include "variants.hpp"

#include <gtest/gtest.h>

#include <GL/gl.h>

#include <string>

extern "C" const gt_demo harness_test_declared; // harness_decl.c

namespace {

const gt_choice kWraps[] = {{"repeat", GL_REPEAT}, {"clamp_to_edge", 0x812F}};
const double kBiases[] = {0.0, -1.0, 1.5};

gt_demo demo_with(const gt_option *options, int count) {
    gt_demo d{};
    d.name = "test_demo";
    d.title = "a test";
    d.options = options;
    d.option_count = count;
    d.width = d.height = 8;
    d.draw = [](const gt_value *, int, int) {};
    return d;
}

const gt_option kOptions[] = {
    {"wrap", 'w', "GL_TEXTURE_WRAP_S", GT_TOKENS(kWraps)},
    {"bias", 'b', "GL_TEXTURE_LOD_BIAS", GT_NUMBER(-2, 4, 0.25, kBiases)}};

TEST(Options, GtOptionsCountsTheArrayInC) {
    EXPECT_EQ(harness_test_declared.option_count, 2);
    EXPECT_EQ(harness_test_declared.options[1].value_count, 2);
    EXPECT_EQ(harness_test_declared.options[0].choice_count, 3);
}

TEST(Options, NumberVariantsAreTheListedValuesInOrder) {
    const gt_demo d = demo_with(kOptions, 2);
    EXPECT_NO_THROW(gt::validate_demo(d));
    const auto variants = gt::all_variants(d);
    ASSERT_EQ(variants.size(), 6u); // 2 wraps x 3 biases
    EXPECT_EQ(gt::describe(d, variants[0]), "wrap=repeat bias=0");
    EXPECT_EQ(gt::describe(d, variants[1]), "wrap=repeat bias=-1");
    EXPECT_EQ(gt::file_stem(d, variants[5]), "wrap-clamp_to_edge_bias-1.5");
    const auto values = gt::option_values(d, variants[5]);
    EXPECT_EQ(values[0].gl, 0x812F);
    EXPECT_DOUBLE_EQ(values[1].number, 1.5);
}

TEST(Options, SetTakesAnyGridValueAndRefusesOthersNamingTheRange) {
    const gt_demo d = demo_with(kOptions, 2);
    gt::Choices c = gt::default_choices(d);
    gt::apply_assignment(d, c, "bias=3.75", "--set");
    EXPECT_DOUBLE_EQ(gt::option_values(d, c)[1].number, 3.75);
    for (const char *bad : {"bias=0.3", "bias=5", "bias=", "bias=1x"}) {
        try {
            gt::apply_assignment(d, c, bad, "--set");
            FAIL() << bad << " was accepted";
        } catch (const gt::UsageError &e) {
            EXPECT_NE(std::string(e.what()).find("a number from -2 to 4 in steps of 0.25"),
                      std::string::npos)
                << e.what();
        }
    }
}

TEST(Options, KeysStepNumbersAndStopAtTheEnds) {
    const gt_demo d = demo_with(kOptions, 2);
    gt::Choices c = gt::default_choices(d); // bias 0
    gt::cycle(d, c, 1, 1);
    EXPECT_DOUBLE_EQ(gt::option_values(d, c)[1].number, 0.25);
    for (int k = 0; k < 100; ++k)
        gt::cycle(d, c, 1, 1);
    EXPECT_DOUBLE_EQ(gt::option_values(d, c)[1].number, 4.0);
    gt::cycle(d, c, 0, -1); // tokens wrap around
    EXPECT_EQ(gt::option_values(d, c)[0].gl, 0x812F);
}

TEST(Declaration, ReservedWindowKeysAreRefused) {
    for (char key : {'q', 'Q', 'h', 'v', 'r', 'p', ' '}) {
        const gt_option o[] = {{"wrap", key, "GL_TEXTURE_WRAP_S", GT_TOKENS(kWraps)}};
        EXPECT_THROW(gt::validate_demo(demo_with(o, 1)), std::logic_error) << key;
    }
}

TEST(Declaration, ValuesOffTheGridAndSharedKeysAreRefused) {
    const double off[] = {0.1};
    const gt_option o1[] = {{"bias", 'b', "GL_TEXTURE_LOD_BIAS", GT_NUMBER(-2, 4, 0.25, off)}};
    EXPECT_THROW(gt::validate_demo(demo_with(o1, 1)), std::logic_error);
    const gt_option o2[] = {{"wrap", 'w', "GL_TEXTURE_WRAP_S", GT_TOKENS(kWraps)},
                            {"wrap2", 'W', "GL_TEXTURE_WRAP_T", GT_TOKENS(kWraps)}};
    EXPECT_THROW(gt::validate_demo(demo_with(o2, 2)), std::logic_error);
}

} // namespace
