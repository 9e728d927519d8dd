#include "headless.hpp"

#include "backend.hpp"
#include "gl_checks.hpp"
#include "ref/c_api.hpp"
#include "reference_views.hpp"
#include "report_csv.hpp"
#include "variants.hpp"
#include "verify.hpp"

#include <GL/gl.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace gt {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct Renderer {
    const gt_demo &demo;
    std::unique_ptr<HeadlessContext> context;
    int width, height;

    std::unique_ptr<GlErrorLog> errors;

    Renderer(const gt_demo &d, const Settings &s)
        : demo(d), width(s.width ? s.width : d.width), height(s.height ? s.height : d.height) {
        context = s.backend == "osmesa" ? make_osmesa_context(d.needs_depth)
                                        : make_egl_context(d.needs_depth);
        context->resize(width, height);
        check_requirements(demo);
        errors = std::make_unique<GlErrorLog>();
        if (demo.init) demo.init();
        const std::string e = errors->take("init()");
        if (!e.empty()) throw std::runtime_error(e); // no variant can be right after that
    }

    // Frame N of the demo: reset(), update(1/60 s) N-1 times, then one draw (frames in
    // between are not drawn: nobody looks at them headless). The reset makes each variant's
    // frame independent of the variants rendered before it. *gl_error: draw()'s errors.
    Image render(const std::vector<gt_value> &values, int frames, std::string *gl_error) {
        if (demo.reset) demo.reset();
        if (demo.update)
            for (int f = 1; f < frames; ++f)
                demo.update(1.0 / 60.0);
        glViewport(0, 0, width, height);
        demo.draw(values.data(), width, height);
        *gl_error = errors->take("draw()");
        return context->read_pixels();
    }

    std::string renderer_name() const {
        const std::string r = gl_renderer();
        return r.substr(0, r.find(' '));
    }
};

struct VariantResult {
    std::string label, stem;
    bool reference_ok = false;
    std::string reason;
    Verdict verdict;
    std::string golden = "not compared"; // "ok", "updated", "missing ...", or a failure reason
    bool golden_ok = false;
    bool has_diff = false;   // diff and mask images were written
    std::string write_error; // a render, diff or mask that could not be written, and why
    double render_ms = 0, reference_ms = 0, verify_ms = 0;
    bool pass() const { return reference_ok && verdict.pass() && golden_ok && write_error.empty(); }
};

// The golden image passes if it is itself a conforming render of the current reference:
// then it and the new render differ by at most each pixel's interval width.
void check_golden(const ref::Expectation &expect, const std::string &path, VariantResult &r) {
    if (!file_exists(path)) {
        r.golden = "missing " + path +
                   " (look at the render, then accept it with "
                   "./gltexlab run --update-references)";
        return;
    }
    Image golden;
    try {
        golden = read_png(path);
    } catch (const std::exception &e) {
        r.golden = std::string("unreadable: ") + e.what(); // say so, and go on to the others
        return;
    }
    if (golden.width != expect.width() || golden.height != expect.height()) {
        r.golden = path + ": size " + std::to_string(golden.width) + "x" +
                   std::to_string(golden.height) + " differs from the render";
        return;
    }
    const Verdict g = verify(expect, golden);
    r.golden_ok = g.pass();
    r.golden = g.pass() ? "ok" : path + " no longer matches the reference: " + g.reason();
}

// What GL draws for declared choices c: c itself, unless --mutate-gl names a wrong state.
Choices drawn_choices(const gt_demo &demo, const Settings &s, Choices c) {
    for (const auto &a : s.mutations)
        apply_assignment(demo, c, a, "--mutate-gl");
    return c;
}

VariantResult run_variant(Renderer &renderer, const Settings &s, const Choices &choices,
                          const Choices &drawn, const std::string &out_png) {
    const gt_demo &demo = renderer.demo;
    VariantResult r;
    r.label = describe(demo, choices);
    r.stem = file_stem(demo, choices);
    // A file that cannot be written fails this variant, named, and the others go on.
    auto write = [&r](const std::string &path, const Image &img) {
        try {
            write_png(path, img);
        } catch (const std::exception &e) {
            r.write_error += (r.write_error.empty() ? "" : "; ") + std::string(e.what());
        }
    };
    auto t0 = Clock::now();
    std::string gl_error;
    const Image image =
        renderer.render(option_values(demo, drawn), s.frames ? s.frames : 1, &gl_error);
    r.render_ms = ms_since(t0);
    if (!out_png.empty()) write(out_png, image);
    if (!s.verify && !s.all_variants && !s.mutation_test) return r;

    t0 = Clock::now();
    auto expect = make_expectation(demo, option_values(demo, choices), renderer.width,
                                   renderer.height, renderer.renderer_name(), &r.reason);
    r.reference_ms = ms_since(t0);
    if (!expect) return r;
    t0 = Clock::now();
    r.verdict = verify(expect->impl, image);
    // A GL error fails the variant even where the image happens to pass: the state it was
    // meant to set was not set.
    r.reference_ok = gl_error.empty();
    r.reason = gl_error.empty() ? r.verdict.reason() : gl_error;
    if (!s.out_dir.empty()) {
        write(s.out_dir + "/" + r.stem + ".expected.png", ideal_image(expect->impl));
        if (!r.verdict.pass()) {
            Image mask; // only failures pay for a second pass that paints the mask
            verify(expect->impl, image, &mask);
            write(s.out_dir + "/" + r.stem + ".diff.png",
                  amplified_difference(expect->impl, image));
            write(s.out_dir + "/" + r.stem + ".mask.png", mask);
            r.has_diff = true;
        }
    }
    if (s.mutation_test || s.no_golden) {
        // The mutation test asks only whether the reference notices; --no-golden renders at a
        // size the golden images were not made at.
        r.golden_ok = true;
    } else {
        const std::string golden = s.references + "/" + r.stem + ".png";
        if (s.update_references && r.verdict.pass()) {
            try { // a failed write leaves the old golden image as it was
                make_directories(s.references);
                write_png(golden, image);
                r.golden = "updated";
                r.golden_ok = true;
            } catch (const std::exception &e) {
                r.golden = std::string("not updated: ") + e.what();
            }
        } else if (s.update_references) {
            r.golden = "not updated: the render fails the reference";
        } else {
            check_golden(expect->impl, golden, r);
        }
    }
    r.verify_ms = ms_since(t0);
    return r;
}

int run_single(Renderer &renderer, const Settings &s) {
    const gt_demo &demo = renderer.demo;
    Choices choices = default_choices(demo);
    for (const auto &a : s.sets)
        apply_assignment(demo, choices, a, "--set");
    const VariantResult r =
        run_variant(renderer, s, choices, drawn_choices(demo, s, choices), s.out);
    if (!r.write_error.empty()) throw std::runtime_error(r.write_error);
    if (!s.verify) return 0;
    printf("%s %s [%s %s]: %s; max error %.2f/255, PSNR %.1f dB; golden: %s\n", demo.name,
           r.label.c_str(), s.backend.c_str(), renderer.renderer_name().c_str(),
           r.pass() ? "pass" : "FAIL", r.verdict.max_error, r.verdict.psnr, r.golden.c_str());
    if (!r.reference_ok || !r.verdict.pass()) printf("  reference: %s\n", r.reason.c_str());
    return r.pass() ? 0 : 1;
}

// The report's golden column: ok, updated, missing, not updated, not compared or FAIL.
std::string golden_column(const VariantResult &r) {
    if (r.golden == "ok" || r.golden == "updated" || r.golden == "not compared") return r.golden;
    if (r.golden.rfind("missing", 0) == 0) return "missing";
    if (r.golden.rfind("not updated", 0) == 0) return "not updated";
    return "FAIL";
}

std::string number(double v) {
    char text[32];
    snprintf(text, sizeof text, "%.3f", v);
    return text;
}

int run_all(Renderer &renderer, const Settings &s) {
    const gt_demo &demo = renderer.demo;
    make_directories(s.out_dir);
    ReportCsv csv(s.out_dir + "/report.csv");
    std::vector<VariantResult> results;
    const auto t0 = Clock::now();
    for (const Choices &c : all_variants(demo)) {
        results.push_back(run_variant(renderer, s, c, drawn_choices(demo, s, c),
                                      s.out_dir + "/" + file_stem(demo, c) + ".png"));
        const VariantResult &r = results.back();
        const std::string golden = golden_column(r);
        std::string reason = r.write_error;
        const char *sep = reason.empty() ? "" : "; ";
        if (!r.reference_ok || !r.verdict.pass())
            reason += sep + r.reason;
        else if (!r.golden_ok)
            reason += sep + ("golden: " + r.golden);
        csv.row({demo.name, r.label, s.backend, renderer.renderer_name(),
                 r.pass() ? "pass" : "FAIL", number(r.verdict.max_error),
                 number(r.verdict.mean_error), number(r.verdict.psnr),
                 std::to_string(r.verdict.outside), golden, number(r.render_ms),
                 number(r.reference_ms), number(r.verify_ms), r.stem, reason});
    }
    const double total_ms = ms_since(t0);

    int passed = 0;
    const VariantResult *worst = &results.front();
    for (const auto &r : results) {
        passed += r.pass();
        if (r.verdict.max_error > worst->verdict.max_error) worst = &r;
    }
    printf("%-16s %2d/%-2zu pass  worst %5.2f/255 (%s)  %s %s  %.0f ms\n", demo.name, passed,
           results.size(), worst->verdict.max_error, worst->label.c_str(), s.backend.c_str(),
           renderer.renderer_name().c_str(), total_ms);
    for (const auto &r : results) {
        if (r.pass()) continue;
        printf("  FAIL %s: ", r.label.c_str());
        if (!r.write_error.empty())
            printf("%s%s", r.write_error.c_str(),
                   r.reference_ok && r.verdict.pass() && r.golden_ok ? "\n" : "; ");
        if (!r.reference_ok || !r.verdict.pass())
            printf("%s%s%s\n", r.reason.c_str(),
                   r.has_diff
                       ? ("; see " + s.out_dir + "/" + r.stem + ".diff.png and .mask.png").c_str()
                       : "",
                   s.update_references ? "; golden not updated" : "");
        else if (!r.golden_ok)
            printf("golden: %s\n", r.golden.c_str());
    }
    const std::string csv_error = csv.finish();
    if (!csv_error.empty()) fprintf(stderr, "%s: %s\n", demo.name, csv_error.c_str());
    return passed == static_cast<int>(results.size()) && csv_error.empty() ? 0 : 1;
}

// For every variant and every option, each other value drawn in GL while the reference keeps
// the declared one must fail verification: the check sees every token its options set.
int run_mutations(Renderer &renderer, const Settings &s) {
    const gt_demo &demo = renderer.demo;
    int cases = 0, caught = 0;
    for (const Choices &c : all_variants(demo)) {
        for (int k = 0; k < demo.option_count; ++k) {
            for (int alt : verified_indices(demo.options[k])) {
                if (alt == c[k]) continue;
                Choices drawn = c;
                drawn[k] = alt;
                const VariantResult r = run_variant(renderer, s, c, drawn, "");
                ++cases;
                const bool detected = r.reference_ok && !r.verdict.pass();
                caught += detected;
                printf("  %-8s %s, GL drew %s=%s: %s\n", detected ? "caught" : "MISSED",
                       r.label.c_str(), demo.options[k].name,
                       value_label(demo.options[k], alt).c_str(),
                       detected ? (std::to_string(r.verdict.outside) + " pixels outside").c_str()
                                : r.reason.c_str());
            }
        }
    }
    printf("%s: %d of %d one-token mutations caught [%s %s]\n", demo.name, caught, cases,
           s.backend.c_str(), renderer.renderer_name().c_str());
    return cases > 0 && caught == cases ? 0 : 1;
}

// Peak bytes a pixel of one variant takes, measured (maximum resident size at 2048x2048 and
// 4096x4096, golden images of the same size, variants passing and failing): 8 to render (GL's
// framebuffer and the image read back), 56 to verify as well (the reference's Expectation, a
// dvec4 ideal and a source: 40; the golden image and OpenImageIO's decode buffer: 8; the mask
// and difference images of a failure are not alive then). Rounded up; the base is the GL
// driver and the program (up to 475 MiB measured, with 16 llvmpipe threads).
constexpr double kRenderBytesPerPixel = 12, kVerifyBytesPerPixel = 64;
constexpr double kBaseBytes = 512.0 * 1024 * 1024;

// Refuses a size whose images will not fit in memory, before anything is allocated: the
// alternative is a bare std::bad_alloc (or a crash inside the GL driver) minutes later.
void check_memory(const gt_demo &demo, const Settings &s) {
    const int w = s.width ? s.width : demo.width, h = s.height ? s.height : demo.height;
    const bool verifies = s.verify || s.all_variants || s.mutation_test;
    const double need = kBaseBytes + static_cast<double>(w) * h *
                                         (verifies ? kVerifyBytesPerPixel : kRenderBytesPerPixel);
    const MemoryAvailable avail = available_memory();
    if (need <= static_cast<double>(avail.bytes)) return;
    auto gib = [](double b) {
        char t[32];
        if (b >= 1024.0 * 1024 * 1024)
            snprintf(t, sizeof t, "%.1f GiB", b / (1024.0 * 1024 * 1024));
        else
            snprintf(t, sizeof t, "%.0f MiB", b / (1024.0 * 1024));
        return std::string(t);
    };
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    throw std::runtime_error((s.width ? "--size " + size : "the default size " + size) + ": " +
                             (verifies ? "rendering and verifying" : "rendering") +
                             " needs about " + gib(need) + ", only " +
                             gib(static_cast<double>(avail.bytes)) + " is available (" +
                             avail.limit + "); choose a smaller --size");
}

} // namespace

int run_headless(const gt_demo &demo, const Settings &settings) {
    check_memory(demo, settings);
    Renderer renderer(demo, settings);
    if (settings.mutation_test) return run_mutations(renderer, settings);
    if (settings.all_variants) return run_all(renderer, settings);
    return run_single(renderer, settings);
}

} // namespace gt
