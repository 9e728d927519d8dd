// The one main() of every demo executable: parse the command line, then a window or headless.
#include "cli.hpp"
#include "headless.hpp"
#include "variants.hpp"
#include "window.hpp"

#include <cctype>
#include <cstdio>
#include <exception>

static void describe_demo(const gt_demo &demo) {
    printf("%s\t%s\n", demo.name, demo.title);
    for (int k = 0; k < demo.option_count; ++k) {
        const gt_option &o = demo.options[k];
        printf("\t%s [%c]: %s\n", o.name, std::toupper(o.key), gt::value_summary(o).c_str());
    }
}

int main(int argc, char **argv) {
    const gt_demo &demo = gt_demo_main;
    try {
        gt::validate_demo(demo);
        const gt::Settings settings = gt::parse_command_line(demo, argc, argv);
        if (settings.help) {
            fputs(gt::usage(demo).c_str(), stdout);
            return 0;
        }
        if (settings.describe) {
            describe_demo(demo);
            return 0;
        }
        return settings.headless ? gt::run_headless(demo, settings)
                                 : gt::run_window(demo, settings);
    } catch (const gt::UsageError &e) {
        fprintf(stderr, "%s: %s\n", demo.name, e.what());
        return 2;
    } catch (const std::exception &e) {
        fprintf(stderr, "%s: %s\n", demo.name, e.what());
        return 1;
    }
}
