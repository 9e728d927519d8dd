#include "headless.hpp"

#include "backend.hpp"
#include "gl_checks.hpp"
#include "notes.hpp"
#include "ref/c_api.hpp"
#include "reference_views.hpp"
#include "report_csv.hpp"
#include "shader_watch.hpp"
#include "variants.hpp"
#include "verify.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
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
    std::vector<std::string> init_notes; // gt_note lines from init()

    const Settings &settings;

    Renderer(const gt_demo &d, const Settings &s)
        : demo(d), width(s.width ? s.width : d.width), height(s.height ? s.height : d.height),
          settings(s) {
        start();
    }

    // A context (with depth and stencil only where the demo needs them) and the demo's init().
    void start() {
        const bool depth = demo.needs_depth || settings.no_skips;
        errors.reset();
        context.reset(); // the old context goes before the new one is made current
        context =
            settings.backend == "osmesa" ? make_osmesa_context(depth) : make_egl_context(depth);
        context->resize(width, height);
        check_requirements(demo);
        errors = std::make_unique<GlErrorLog>();
        init_notes.clear(); // --no-skips starts again per variant
        if (demo.init) {
            NoteCapture capture(init_notes);
            demo.init();
        }
        const std::string e = errors->take("init()");
        if (!e.empty()) throw std::runtime_error(e); // no variant can be right after that
    }

    // Frame N of the demo: reset(), update(1/60 s) N-1 times, then one draw (frames in
    // between are not drawn: nobody looks at them headless). The reset makes each variant's
    // frame independent of the variants rendered before it. *gl_error: draw()'s errors;
    // *notes its gt_note lines.
    Image render(const std::vector<gt_value> &values, int frames, std::string *gl_error,
                 std::vector<std::string> *notes = nullptr) {
        std::vector<std::string> discarded; // the shader mutation test prints no notes
        if (settings.no_skips) start(); // no context, texture or shader shared with a variant
        if (demo.reset) demo.reset();
        if (demo.update)
            for (int f = 1; f < frames; ++f) {
                demo.update(1.0 / 60.0);
                if (!settings.no_skips) continue;
                glViewport(0, 0, width, height); // --no-skips: the frames between drawn too
                demo.draw(values.data(), width, height);
            }
        glViewport(0, 0, width, height);
        {
            NoteCapture capture(notes ? *notes : discarded);
            demo.draw(values.data(), width, height);
        }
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
    std::vector<std::string> notes; // gt_note lines of its draw()
    Image render;                   // kept only where run_variant returns a mask
    bool pass() const { return reference_ok && verdict.pass() && golden_ok && write_error.empty(); }
};

// The golden image passes if it is itself a conforming render of the current reference:
// then it and the new render differ by at most each pixel's interval width. A golden image
// byte-identical to the render (r.verdict's image) has the render's verdict, since verify
// depends only on the expectation and the bytes: it is not verified twice unless --no-skips
// asks.
void check_golden(const ref::Expectation &expect, const std::string &path, VariantResult &r,
                  const Image &render, bool no_skips) {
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
    const bool same = !no_skips && golden.rgba == render.rgba;
    const Verdict g = same ? r.verdict : verify(expect, golden, nullptr, VerifyExtent::every_pixel, no_skips);
    r.golden_ok = g.pass();
    r.golden = g.pass() ? "ok" : path + " no longer matches the reference: " + g.reason();
}

// What GL draws for declared choices c: c itself, unless --mutate-gl names a wrong state.
Choices drawn_choices(const gt_demo &demo, const Settings &s, Choices c) {
    for (const auto &a : s.mutations)
        apply_assignment(demo, c, a, "--mutate-gl");
    return c;
}

// outside_mask, when given: every pixel is verified and the failure mask returned there.
VariantResult run_variant(Renderer &renderer, const Settings &s, const Choices &choices,
                          const Choices &drawn, const std::string &out_png,
                          Image *outside_mask = nullptr) {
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
        renderer.render(option_values(demo, drawn), s.frames ? s.frames : 1, &gl_error, &r.notes);
    r.render_ms = ms_since(t0);
    if (!out_png.empty()) write(out_png, image);
    if (!s.verify && !s.all_variants && !s.mutation_test) return r;

    t0 = Clock::now();
    auto expect = make_expectation(demo, option_values(demo, choices), renderer.width,
                                   renderer.height, renderer.renderer_name(), &r.reason);
    r.reference_ms = ms_since(t0);
    if (!expect) return r;
    t0 = Clock::now();
    // GT_VERIFY_STOP_AT_FIRST=1 (the token-change test) and --mutation-test need only know
    // whether a pixel is outside; a noticed change would otherwise pay for bounds everywhere.
    const char *stop_env = getenv("GT_VERIFY_STOP_AT_FIRST");
    const VerifyExtent extent =
        !outside_mask && !s.no_skips && (s.mutation_test || (stop_env && !strcmp(stop_env, "1")))
            ? VerifyExtent::stop_at_first_outside
            : VerifyExtent::every_pixel;
    // Where a failure would write its mask, the one verification pass paints it (a cheap pass
    // over the pixels): a failing variant then pays for its bounds once, not twice. The mask
    // is the same as a second pass would paint: same image, same bounds, same extent.
    Image painted;
    Image *mask_out = outside_mask;
    if (!mask_out && !s.out_dir.empty() && extent == VerifyExtent::every_pixel) mask_out = &painted;
    r.verdict = verify(expect->impl, image, mask_out, extent, s.no_skips);
    if (outside_mask) r.render = image;
    // A GL error fails the variant even where the image happens to pass: the state it was
    // meant to set was not set.
    r.reference_ok = gl_error.empty();
    r.reason = gl_error.empty() ? r.verdict.reason() : gl_error;
    if (!s.out_dir.empty()) {
        write(s.out_dir + "/" + r.stem + ".expected.png", ideal_image(expect->impl));
        if (const char *b = getenv("GLTEXLAB_WRITE_BOUNDS"); b && !strcmp(b, "1")) {
            Image lo, hi;
            bounds_images(expect->impl, lo, hi);
            write(s.out_dir + "/" + r.stem + ".lo.png", lo);
            write(s.out_dir + "/" + r.stem + ".hi.png", hi);
        }
        if (!r.verdict.pass() && !r.verdict.stopped_at_first) {
            // Only failures write the mask and the difference. The mask is the pass's, unless
            // that pass stopped early by design (then a pass over every pixel paints it).
            Image mask;
            if (!mask_out)
                verify(expect->impl, image, &mask, VerifyExtent::every_pixel, s.no_skips);
            write(s.out_dir + "/" + r.stem + ".diff.png",
                  amplified_difference(expect->impl, image));
            write(s.out_dir + "/" + r.stem + ".mask.png", mask_out ? *mask_out : mask);
            r.has_diff = true;
        } else if (s.no_skips) { // the same work for a pass, not written (its outputs stay)
            Image mask;
            verify(expect->impl, image, &mask, VerifyExtent::every_pixel, true);
            encode_png(amplified_difference(expect->impl, image));
            encode_png(mask);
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
                write_png(golden, image, PngEncoding::small); // kept in the repository
                r.golden = "updated";
                r.golden_ok = true;
            } catch (const std::exception &e) {
                r.golden = std::string("not updated: ") + e.what();
            }
        } else if (s.update_references) {
            r.golden = "not updated: the render fails the reference";
        } else {
            check_golden(expect->impl, golden, r, image, s.no_skips);
        }
    }
    r.verify_ms = ms_since(t0);
    return r;
}

// The demo's notes, after the harness's lines: init()'s, then each distinct line its draw()
// gave over the variants run, indented under the result.
void print_notes(const Renderer &renderer, const std::vector<const VariantResult *> &results) {
    std::vector<std::string> lines = renderer.init_notes;
    for (const VariantResult *r : results)
        add_distinct(lines, r->notes);
    for (const auto &l : lines)
        printf("  %s\n", l.c_str());
}

int run_single(Renderer &renderer, const Settings &s) {
    const gt_demo &demo = renderer.demo;
    Choices choices = default_choices(demo);
    for (const auto &a : s.sets)
        apply_assignment(demo, choices, a, "--set");
    const VariantResult r =
        run_variant(renderer, s, choices, drawn_choices(demo, s, choices), s.out);
    if (!r.write_error.empty()) throw std::runtime_error(r.write_error);
    if (!s.verify) {
        print_notes(renderer, {&r});
        return 0;
    }
    printf("%s %s [%s %s]: %s; max error %.2f/255, PSNR %.1f dB; golden: %s\n", demo.name,
           r.label.c_str(), s.backend.c_str(), renderer.renderer_name().c_str(),
           r.pass() ? "pass" : "FAIL", r.verdict.max_error, r.verdict.psnr, r.golden.c_str());
    if (!r.reference_ok || !r.verdict.pass()) printf("  reference: %s\n", r.reason.c_str());
    print_notes(renderer, {&r});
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
    std::vector<const VariantResult *> all;
    for (const auto &r : results)
        all.push_back(&r);
    print_notes(renderer, all);
    const std::string csv_error = csv.finish();
    if (!csv_error.empty()) fprintf(stderr, "%s: %s\n", demo.name, csv_error.c_str());
    return passed == static_cast<int>(results.size()) && csv_error.empty() ? 0 : 1;
}

// For every variant and every option, each other value drawn in GL while the reference keeps
// the declared one must fail verification: the check sees every token its options set.
// Pixels outside in mask (verify's failure mask: outside is pure red, the rest the render
// dimmed to at most 63) that are inside in base.
long newly_outside(const Image &mask, const Image &base) {
    long n = 0;
    for (int y = 0; y < mask.height; ++y)
        for (int x = 0; x < mask.width; ++x)
            n += mask.pixel(x, y)[0] == 255 && base.pixel(x, y)[0] != 255;
    return n;
}

int run_mutations(Renderer &renderer, const Settings &s) {
    const gt_demo &demo = renderer.demo;
    int cases = 0, caught = 0, same = 0;
    for (const Choices &c : all_variants(demo)) {
        // The variant as declared first: a Mesa defect may make it fail unchanged (an expected
        // failure). Then a change is caught only by pixels outside that the unchanged render
        // keeps inside, so every pixel of both is verified; otherwise the first pixel outside
        // is enough.
        Image base_mask;
        const VariantResult base = run_variant(renderer, s, c, c, "", &base_mask);
        const bool base_fails = !base.reference_ok || !base.verdict.pass();
        for (int k = 0; k < demo.option_count; ++k) {
            for (int alt : verified_indices(demo.options[k])) {
                if (alt == c[k]) continue;
                Choices drawn = c;
                drawn[k] = alt;
                Image mask;
                const VariantResult r =
                    run_variant(renderer, s, c, drawn, "", base_fails ? &mask : nullptr);
                ++cases;
                const long outside = base_fails ? newly_outside(mask, base_mask) : r.verdict.outside;
                const bool detected = r.reference_ok && outside > 0;
                caught += detected;
                // Where the unchanged variant fails (a Mesa defect) and the driver draws the
                // change byte for byte as the unchanged variant, no check can see it: reported,
                // not counted as caught. A passing variant drawn the same is missed.
                if (!detected && base_fails && r.reference_ok && r.render.rgba == base.render.rgba) {
                    ++same;
                    printf("  %-8s %s, GL drew %s=%s: byte-identical to the unchanged render, which "
                           "fails already (%s)\n",
                           "same", r.label.c_str(), demo.options[k].name,
                           value_label(demo.options[k], alt).c_str(), base.reason.c_str());
                    continue;
                }
                const std::string what =
                    base_fails ? std::to_string(outside) + " pixels outside that the unchanged "
                                                           "render (failing already: " +
                                     std::to_string(base.verdict.outside) + ") keeps inside"
                           : r.verdict.stopped_at_first
                               ? "a pixel outside at (" + std::to_string(r.verdict.worst_x) + ", " +
                                     std::to_string(r.verdict.worst_y) + ")"
                               : std::to_string(outside) + " pixels outside";
                printf("  %-8s %s, GL drew %s=%s: %s\n", detected ? "caught" : "MISSED",
                       r.label.c_str(), demo.options[k].name,
                       value_label(demo.options[k], alt).c_str(),
                       detected ? what.c_str() : r.reason.c_str());
            }
        }
    }
    printf("%s: %d of %d one-token mutations caught", demo.name, caught, cases);
    if (same)
        printf(", %d drawn byte-identical to an unchanged variant that fails already (a Mesa "
               "defect: no check can see them)",
               same);
    printf(" [%s %s]\n", s.backend.c_str(), renderer.renderer_name().c_str());
    return cases > 0 && caught + same == cases && caught > 0 ? 0 : 1;
}

// Shader mutants listed as equivalent (GT_SHADER_EQUIVALENCES names the file): lines
// "DEMO FILE LINE:COLUMN FROM TO why"; each must leave every render byte-identical.
std::vector<std::string> listed_equivalences(const std::string &demo) {
    std::vector<std::string> keys;
    const char *path = std::getenv("GT_SHADER_EQUIVALENCES");
    if (!path || !*path) return keys;
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error(std::string("GT_SHADER_EQUIVALENCES ") + path + ": cannot read");
    for (std::string line; std::getline(in, line);) {
        std::istringstream words(line);
        std::string d, file, at, from, to;
        if (!(words >> d >> file >> at >> from >> to) || d != demo) continue;
        keys.push_back(file + " " + at + " " + from + " " + to);
    }
    return keys;
}

// Every one-token change of the demo's shaders (shader_watch.hpp, shader_mutants), compiled in
// place of the program's code, must make some variant fail verification. A change that does
// not compile is the compiler's catch, counted apart; one that leaves every render
// byte-identical is "no effect", allowed only if listed (an equivalent mutant, with its reason);
// one that changes the image within the bounds is MISSED. Variants are tried in order and a
// mutant is caught at its first failing one.
int run_shader_mutations(Renderer &renderer, const Settings &s) {
    const gt_demo &demo = renderer.demo;
    const auto programs = watched_programs();
    if (programs.empty()) {
        fprintf(stderr, "%s: --shader-mutation-test: the demo loads no GLSL program\n", demo.name);
        return 1;
    }
    const auto equivalent = listed_equivalences(demo.name);
    const auto variants = all_variants(demo);
    const int frames = s.frames ? s.frames : 1;
    // The unchanged renders: each must pass.
    std::vector<Image> baseline;
    for (const Choices &c : variants) {
        std::string gl_error, reason;
        baseline.push_back(renderer.render(option_values(demo, c), frames, &gl_error));
        auto expect = make_expectation(demo, option_values(demo, c), renderer.width,
                                       renderer.height, renderer.renderer_name(), &reason);
        if (!expect || !gl_error.empty() || !verify(expect->impl, baseline.back()).pass()) {
            fprintf(stderr, "%s: --shader-mutation-test: %s fails unchanged: %s\n", demo.name,
                    describe(demo, c).c_str(),
                    !gl_error.empty() ? gl_error.c_str() : reason.c_str());
            return 1;
        }
    }
    int cases = 0, caught = 0, compile_errors = 0, listed = 0, missed = 0;
    auto base = [](const std::string &p) { return p.substr(p.find_last_of('/') + 1); };
    for (const auto &prog : programs) {
        const std::string sources[2] = {read_shader_file(prog.vertex_path),
                                        read_shader_file(prog.fragment_path)};
        const std::string paths[2] = {prog.vertex_path, prog.fragment_path};
        for (int which = 0; which < 2; ++which) {
            for (const ShaderMutant &m : shader_mutants(sources[which])) {
                ++cases;
                const std::string where = base(paths[which]) + ":" + std::to_string(m.line) + ":" +
                                          std::to_string(m.column);
                const std::string key = base(paths[which]) + " " + std::to_string(m.line) + ":" +
                                        std::to_string(m.column) + " " + m.from + " " + m.to;
                const bool is_listed =
                    std::find(equivalent.begin(), equivalent.end(), key) != equivalent.end();
                std::string error;
                const bool built =
                    rebuild_program(prog.program, paths[0], which ? sources[0] : m.source, paths[1],
                                    which ? m.source : sources[1], &error);
                std::string verdict, detail;
                if (!built) {
                    ++compile_errors;
                    verdict = "compile";
                    detail = "does not compile or link";
                } else {
                    bool changed = false, failed = false;
                    for (size_t v = 0; v < variants.size() && !failed; ++v) {
                        std::string gl_error, reason;
                        const Image image =
                            renderer.render(option_values(demo, variants[v]), frames, &gl_error);
                        if (image.rgba == baseline[v].rgba && gl_error.empty()) continue;
                        changed = true;
                        auto expect =
                            make_expectation(demo, option_values(demo, variants[v]), renderer.width,
                                             renderer.height, renderer.renderer_name(), &reason);
                        const Verdict r = expect ? verify(expect->impl, image) : Verdict{};
                        if (!gl_error.empty() || !expect || !r.pass()) {
                            failed = true;
                            detail =
                                describe(demo, variants[v]) + ": " +
                                (gl_error.empty() ? std::to_string(r.outside) + " pixels outside"
                                                  : gl_error);
                        }
                    }
                    if (failed && !is_listed) {
                        ++caught;
                        verdict = "caught";
                    } else if (!changed && is_listed) {
                        ++listed;
                        verdict = "equivalent";
                        detail = "listed; every render byte-identical";
                    } else {
                        ++missed;
                        verdict = "MISSED";
                        detail = is_listed ? "listed as equivalent, but it changes the image"
                                 : changed ? "the image changes inside the bounds"
                                           : "no effect on any render (an equivalent mutant? list "
                                             "it with its reason)";
                    }
                }
                printf("  %-10s %s '%s' -> '%s': %s\n", verdict.c_str(), where.c_str(),
                       m.from.c_str(), m.to.c_str(), detail.c_str());
                fflush(stdout);
            }
        }
        // Each mutant replaced the whole program: only the last one needs undoing.
        std::string error;
        if (!rebuild_program(prog.program, paths[0], sources[0], paths[1], sources[1], &error))
            throw std::runtime_error("the unchanged shaders no longer build: " + error);
    }
    printf("%s: %d of %d shader mutations caught, %d do not compile, %d listed equivalent, %d "
           "missed [%s %s %dx%d]\n",
           demo.name, caught, cases, compile_errors, listed, missed, s.backend.c_str(),
           renderer.renderer_name().c_str(), renderer.width, renderer.height);
    return cases > 0 && missed == 0 ? 0 : 1;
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
    const bool verifies = s.verify || s.all_variants || s.mutation_test || s.shader_mutation_test;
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
    if (settings.shader_mutation_test) return run_shader_mutations(renderer, settings);
    if (settings.all_variants) return run_all(renderer, settings);
    return run_single(renderer, settings);
}

} // namespace gt
