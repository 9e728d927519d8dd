// The one main() of every demo executable: parse the command line, then a window or headless.
#include "cli.hpp"
#include "headless.hpp"
#include "ref/freed_memory.hpp"
#include "variants.hpp"
#include "window.hpp"

#include <cctype>
#include <csignal>
#include <cstdio>
#include <exception>
#include <new>
#include <string>

static void describe_demo(const gt_demo &demo) {
    printf("%s\t%s\n", demo.name, demo.title);
    for (int k = 0; k < demo.option_count; ++k) {
        const gt_option &o = demo.options[k];
        printf("\t%s [%c]: %s\n", o.name, std::toupper(o.key), gt::value_summary(o).c_str());
    }
}

// One line, whatever the message quotes: a control character from an argument is escaped.
static std::string one_line(const char *message) {
    std::string out;
    for (const char *c = message; *c; ++c) {
        if (static_cast<unsigned char>(*c) >= 0x20 && *c != 0x7f) {
            out += *c;
        } else {
            char hex[8];
            snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(*c));
            out += hex;
        }
    }
    return out;
}

int main(int argc, char **argv) {
    const gt_demo &demo = gt_demo_main;
    // A file-size limit (ulimit -f) then fails the write with EFBIG, which is reported and
    // named, instead of killing the process.
    signal(SIGXFSZ, SIG_IGN);
    // Variant after variant allocates the same images and buffers: keep the memory.
    gt::ref::keep_freed_memory();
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
        fprintf(stderr, "%s: %s\n", demo.name, one_line(e.what()).c_str());
        return 2;
    } catch (const std::bad_alloc &) {
        fprintf(stderr, "%s: out of memory (try a smaller --size)\n", demo.name);
        return 1;
    } catch (const std::exception &e) {
        fprintf(stderr, "%s: %s\n", demo.name, one_line(e.what()).c_str());
        return 1;
    }
}
