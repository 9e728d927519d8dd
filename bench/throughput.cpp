// Throughput of the reference against llvmpipe and softpipe on one scene: a 512x512 textured
// ground plane in perspective (projective texcoords, lambda from about 1 to 4, footprints up
// to 4:1), a 256x256 RGBA texture with a full mip chain, for NEAREST, LINEAR, trilinear
// (LINEAR_MIPMAP_LINEAR) and trilinear with 16x anisotropy. Reports Mpixel/s of the
// reference's ideal image (what every verification computes), of its bounds (computed only
// where a render misses the ideal), and of each driver's frame, all in the same run.
// Writes throughput.csv (bench/results/ or --out-dir); bench/plot.py throughput draws it.
//
//   bench_throughput [--frames N] [--rounds R] [--out-dir DIR] [--quick]
//                                        all engines (drivers run as child processes),
//                                        R rounds of all of them (default 3), each engine's
//                                        median over the rounds: a load that drifts during
//                                        the run then weighs on every engine alike;
//                                        --quick: a 64x64 frame, 2 frames, 1 round (for the
//                                        test that the outputs are well formed)
//   bench_throughput --reference-only    the reference alone (for a profiler)
//   bench_throughput --filter NAME       one filter case only (nearest, linear, trilinear,
//                                        aniso16), with any of the above
//   bench_throughput --gl DRIVER         one driver's numbers as CSV lines (internal;
//                                        DRIVER reference: one round of the reference's)
#include "backend.hpp"
#include "bench_args.hpp"
#include "gl_state.hpp"
#include "ref/anisotropic.hpp"
#include "ref/expectation.hpp"
#include "ref/freed_memory.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/mipmap.hpp"
#include "ref/projective.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr int kTexture = 256;
int g_size = 512;     // the frame's side; --quick makes it 64
std::string g_filter; // --filter: the one case to run; empty: all

struct FilterCase {
    const char *name;
    int min_filter, mag_filter;
    float anisotropy;
};
const FilterCase kCases[] = {{"nearest", GL_NEAREST, GL_NEAREST, 1},
                             {"linear", GL_LINEAR, GL_LINEAR, 1},
                             {"trilinear", GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 1},
                             {"aniso16", GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 16}};

// s = S / Q, t = T / Q: Q grows 1 -> 4 from the bottom of the window to the top, so texels
// per pixel grow with it, four times faster along t than along s near the top.
gt::ref::ProjectiveMap ground_plane() {
    gt::ref::ProjectiveMap m;
    const double size = g_size;
    m.q = {0, 3.0 / size, 1};
    m.s = {8.0 / size, 0, -4};
    m.t = {0, 24.0 / size, 0};
    return m;
}

// Random texels on level 0 and gluBuild2DMipmaps' levels below, so every level has detail.
std::shared_ptr<const gt::ref::Texture> reference_texture() {
    std::mt19937 rng(7);
    std::vector<std::uint8_t> base(kTexture * kTexture * 4);
    for (auto &b : base)
        b = static_cast<std::uint8_t>(rng() & 255);
    return std::make_shared<const gt::ref::Texture>(
        gt::ref::glu_build_mipmaps(GL_TEXTURE_2D, GL_RGBA, kTexture, kTexture, 1, base.data()));
}

gt::ref::Sampler sampler(const FilterCase &f) {
    gt::ref::Sampler s;
    s.min_filter = f.min_filter;
    s.mag_filter = f.mag_filter;
    s.max_anisotropy = f.anisotropy;
    return s;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The process's CPU time, all threads: on a shared machine, the work a frame took whatever
// share of the CPUs the process got.
double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// cpu_seconds() once the reference's worker threads have gone back to sleep: a thread's CPU
// time reaches the process's clock when it is switched out or at a timer tick, so a worker
// that has just finished a frame may not be counted yet. They sleep within microseconds of
// the frame's end; 2 ms covers that with a wide margin (the sleep itself costs no CPU time).
double cpu_seconds_settled() {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return cpu_seconds();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// One driver: each filter's median frame time over `frames` frames after 3 warm-up frames
// (the first compiles the shader variant).
int run_gl(const std::string &driver, int frames) {
    setenv("GALLIUM_DRIVER", driver.c_str(), 1);
    auto ctx = gt::make_egl_context(false);
    ctx->resize(g_size, g_size);
    if (gt::gl_renderer().find(driver) == std::string::npos) {
        std::fprintf(stderr, "bench_throughput: --gl %s: got renderer %s\n", driver.c_str(),
                     gt::gl_renderer().c_str());
        return 1;
    }
    gt::gl_window_coordinates(g_size, g_size);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    gt::gl_upload_levels(GL_TEXTURE_2D, *reference_texture());
    const gt::ref::ProjectiveMap map = ground_plane();
    for (const FilterCase &f : kCases) {
        if (!g_filter.empty() && g_filter != f.name) continue;
        gt::gl_apply_sampler(GL_TEXTURE_2D, sampler(f));
        std::vector<double> times, cpu;
        for (int k = 0; k < frames + 3; ++k) {
            const auto t0 = std::chrono::steady_clock::now();
            const double c0 = cpu_seconds(); // llvmpipe's threads are this process's too
            glClear(GL_COLOR_BUFFER_BIT);
            gt::gl_draw_projective_quad(map, 0, 0, g_size, g_size);
            glFinish();
            if (k >= 3) {
                times.push_back(seconds_since(t0));
                cpu.push_back(cpu_seconds_settled() - c0); // as the reference's is read
            }
        }
        std::printf("%s,%s,%.6f,%.6f\n", f.name, driver.c_str(), median(times), median(cpu));
    }
    return glGetError() == GL_NO_ERROR ? 0 : 1;
}

struct Row {
    std::string filter, engine;
    double seconds;
    double cpu_seconds = 0; // the process's CPU time over the same interval (all threads)
};

std::vector<Row> run_reference(int frames) {
    const auto tex = reference_texture();
    const gt::ref::ProjectiveMap map = ground_plane();
    std::vector<Row> rows;
    for (const FilterCase &f : kCases) {
        if (!g_filter.empty() && g_filter != f.name) continue;
        const gt::ref::Sampler smp = sampler(f);
        std::vector<double> ideal, bounds, bounds_cpu, ideal1, cpu1, cpu2;
        // The ideal on one thread and on the default count (one per CPU), frame by frame
        // alternating, with the CPU time each took: wall / CPU tells waiting for a CPU apart
        // from work that grows with the threads (memory bandwidth, a shared core).
        for (int k = 0; k < frames; ++k) {
            gt::ref::Expectation e1(g_size, g_size);
            gt::ref::set_ideal_threads(1);
            auto t0 = std::chrono::steady_clock::now();
            double c0 = cpu_seconds();
            gt::ref::expect_projective(e1, tex, smp, map, 0, 0, g_size, g_size);
            ideal1.push_back(seconds_since(t0));
            cpu1.push_back(cpu_seconds_settled() - c0);
            gt::ref::set_ideal_threads(0);
            gt::ref::Expectation e(g_size, g_size);
            t0 = std::chrono::steady_clock::now();
            c0 = cpu_seconds();
            gt::ref::expect_projective(e, tex, smp, map, 0, 0, g_size, g_size);
            ideal.push_back(seconds_since(t0));
            cpu2.push_back(cpu_seconds_settled() - c0);
            if (k > 0) continue; // the bounds are slow and stable: once is enough
            t0 = std::chrono::steady_clock::now();
            c0 = cpu_seconds();
            glm::u8vec4 lo, hi;
            long width = 0;
            for (int y = 0; y < g_size; ++y)
                for (int x = 0; x < g_size; ++x) {
                    e.byte_bounds(x, y, lo, hi);
                    width += hi.r - lo.r;
                }
            bounds.push_back(seconds_since(t0));
            bounds_cpu.push_back(cpu_seconds() - c0); // one thread: its CPU time
            std::fprintf(stderr, "  %s: mean bound width %.1f/255\n", f.name,
                         static_cast<double>(width) / (g_size * g_size));
        }
        rows.push_back({f.name, "reference ideal", median(ideal), median(cpu2)});
        rows.push_back({f.name, "reference ideal (1 thread)", median(ideal1), median(cpu1)});
        rows.push_back({f.name, "reference bounds (1 thread)", median(bounds), median(bounds_cpu)});
    }
    return rows;
}

std::vector<Row> run_driver(const char *self, const std::string &driver, int frames) {
    const std::string command = std::string("'") + self + "' --gl " + driver + " --frames " +
                                std::to_string(frames) + " --size " + std::to_string(g_size) +
                                (g_filter.empty() ? "" : " --filter " + g_filter);
    std::vector<Row> rows;
    FILE *pipe = popen(command.c_str(), "r");
    if (!pipe) return rows;
    char line[256];
    while (std::fgets(line, sizeof line, pipe)) {
        char filter[64], engine[64];
        double seconds, cpu = 0;
        if (std::sscanf(line, "%63[^,],%63[^,],%lf,%lf", filter, engine, &seconds, &cpu) >= 3)
            rows.push_back({filter, engine, seconds, cpu});
    }
    if (pclose(pipe) != 0 || rows.empty()) {
        std::fprintf(stderr, "bench_throughput: %s failed\n", command.c_str());
        std::exit(1);
    }
    return rows;
}

} // namespace

int main(int argc, char **argv) try {
    // As every demo process does (common/main.cpp): frame after frame reuses the memory, as a
    // driver reuses its framebuffer, instead of faulting 8 MiB in again.
    gt::ref::keep_freed_memory();
    int frames = 20, rounds = 3;
    bool reference_only = false;
    std::string gl_driver, out_dir = GT_BENCH_RESULTS;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        if (a == "--frames") {
            if (k + 1 == argc) {
                std::fprintf(stderr, "bench_throughput: --frames needs a number\n");
                return 2;
            }
            frames = gt::bench::parse_count(argv[++k], "bench_throughput", "--frames");
        } else if (a == "--rounds") {
            if (k + 1 == argc) {
                std::fprintf(stderr, "bench_throughput: --rounds needs a number\n");
                return 2;
            }
            rounds = gt::bench::parse_count(argv[++k], "bench_throughput", "--rounds");
        } else if (a == "--quick") {
            g_size = 64;
            frames = 2;
            rounds = 1;
        } else if (a == "--size" && k + 1 < argc) { // internal: the parent's --quick
            g_size = gt::bench::parse_count(argv[++k], "bench_throughput", "--size");
        } else if (a == "--out-dir" && k + 1 < argc) {
            out_dir = argv[++k];
        } else if (a == "--reference-only") {
            reference_only = true; // for profiling the reference
        } else if (a == "--filter") {
            if (k + 1 == argc) {
                std::fprintf(stderr, "bench_throughput: --filter needs a name\n");
                return 2;
            }
            g_filter = argv[++k];
            bool known = false;
            for (const FilterCase &f : kCases)
                known = known || g_filter == f.name;
            if (!known) {
                std::fprintf(stderr,
                             "bench_throughput: --filter %s: not a filter case (nearest, linear, "
                             "trilinear, aniso16)\n",
                             g_filter.c_str());
                return 2;
            }
        } else if (a == "--gl" && k + 1 < argc) {
            gl_driver = argv[++k];
        } else {
            std::fprintf(stderr,
                         "bench_throughput: unknown option %s (use --frames N, --rounds R, "
                         "--reference-only, --filter NAME, --out-dir DIR, --quick)\n",
                         a.c_str());
            return 2;
        }
    }
    if (gl_driver == "reference") { // one round of the reference, as CSV lines (internal)
        for (const Row &r : run_reference(frames))
            std::printf("%s,%s,%.6f,%.6f\n", r.filter.c_str(), r.engine.c_str(), r.seconds,
                        r.cpu_seconds);
        return 0;
    }
    if (!gl_driver.empty()) return run_gl(gl_driver, frames);

    // Every round measures every engine; each row is the median of its rounds.
    std::map<std::pair<std::string, std::string>, std::vector<double>> per_round, cpu_round;
    std::vector<Row> order;
    auto add = [&](const std::vector<Row> &more) {
        for (const Row &r : more) {
            auto &v = per_round[{r.filter, r.engine}];
            if (v.empty()) order.push_back(r);
            v.push_back(r.seconds);
            cpu_round[{r.filter, r.engine}].push_back(r.cpu_seconds);
        }
    };
    for (int round = 0; round < rounds; ++round) {
        std::fprintf(stderr, "bench_throughput: round %d of %d\n", round + 1, rounds);
        // Each round of each engine in a fresh process, the reference's as the drivers' always
        // were: no round inherits another's heap, caches or threads. (In the process that had
        // run the drivers' rounds, the reference's two-thread frames once took twice the CPU
        // time of its one-thread frames from the second round on.)
        add(reference_only ? run_reference(frames) : run_driver(argv[0], "reference", frames));
        for (const char *driver : {"llvmpipe", "softpipe"}) {
            if (reference_only) break;
            add(run_driver(argv[0], driver, driver[0] == 'l' ? frames : frames / 4 + 1));
        }
    }
    std::vector<Row> rows;
    for (Row r : order) {
        r.seconds = median(per_round[{r.filter, r.engine}]);
        r.cpu_seconds = median(cpu_round[{r.filter, r.engine}]);
        rows.push_back(r);
    }
    const std::filesystem::path dir = out_dir;
    std::filesystem::create_directories(dir);
    const std::string csv = (dir / "throughput.csv").string();
    std::ofstream out(csv);
    out << "filter,engine,size,ms_per_frame,mpixel_per_s,cpu_ms_per_frame,mpixel_per_cpu_s\n";
    std::printf("%-10s %-28s %10s %10s %10s %10s\n", "filter", "engine", "ms/frame", "Mpixel/s",
                "CPU ms", "Mpx/CPU-s");
    for (const Row &r : rows) {
        const double mpix = double(g_size) * g_size / r.seconds / 1e6;
        const double cpu_mpix =
            r.cpu_seconds > 0 ? double(g_size) * g_size / r.cpu_seconds / 1e6 : 0;
        out << r.filter << "," << r.engine << "," << g_size << "," << r.seconds * 1e3 << "," << mpix
            << "," << r.cpu_seconds * 1e3 << "," << cpu_mpix << "\n";
        std::printf("%-10s %-28s %10.2f %10.1f %10.2f %10.1f\n", r.filter.c_str(), r.engine.c_str(),
                    r.seconds * 1e3, mpix, r.cpu_seconds * 1e3, cpu_mpix);
    }
    // Thread scaling of the ideal: speedup = (CPU time on 1 thread / CPU time on N) x (CPUs
    // busy on N / CPUs busy on 1); the first factor is work lost to sharing (memory, caches,
    // a hyperthread sibling, imbalance shows in the second), the second is CPUs obtained.
    const std::string scaling_csv = (dir / "thread_scaling.csv").string();
    std::ofstream scaling(scaling_csv);
    scaling << "filter,threads,wall_ms,cpu_ms,cpus_busy\n";
    for (const Row &r : rows) {
        if (r.engine.rfind("reference ideal", 0) != 0) continue;
        const bool one = r.engine.find("1 thread") != std::string::npos;
        const unsigned n =
            one ? 1 : std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
        scaling << r.filter << "," << n << "," << r.seconds * 1e3 << "," << r.cpu_seconds * 1e3
                << "," << r.cpu_seconds / r.seconds << "\n";
    }
    for (const FilterCase &f : kCases) {
        auto find = [&](const char *engine) {
            for (const Row &r : rows)
                if (r.filter == f.name && r.engine == engine) return r;
            return Row{};
        };
        const Row one = find("reference ideal (1 thread)"), all = find("reference ideal");
        if (one.seconds <= 0 || all.seconds <= 0 || all.cpu_seconds <= 0) continue;
        std::printf("%-10s ideal scaling %.2fx = work %.2fx (CPU time 1 thread / all) x CPUs busy "
                    "%.2f / %.2f\n",
                    f.name, one.seconds / all.seconds, one.cpu_seconds / all.cpu_seconds,
                    all.cpu_seconds / all.seconds, one.cpu_seconds / one.seconds);
    }
    std::printf("wrote %s (plot: bench/plot.py throughput %s)\n", csv.c_str(), dir.c_str());
    return out ? 0 : 1;
} catch (const std::exception &e) {
    std::fprintf(stderr, "bench_throughput: %s\n", e.what());
    return 1;
}
