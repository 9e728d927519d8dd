// How many boids the boids demo can animate at 60 frames per second: per flock size, the mean
// time of one frame's work over many frames: one step of the flock (common/sim/boids.h, the
// spatial grid included) and the demo's drawing of it (its three obstacles as 16-gons and one
// triangle per boid in one glBegin(GL_TRIANGLES), in its 320 x 200 frame) until glFinish
// returns. The window adds a copy of that frame to the screen and the overlay, a cost that does
// not grow with the flock (bench/boids.sh measures it in a real window). Run it where the
// question is asked: llvmpipe, LP_NUM_THREADS=2, two cores (bench/boids.sh does). Writes
// DIR/boids.csv; the last line printed names the largest flock whose frame fits in 1/60 s.
// Beside the wall time it records the process's CPU time per frame (every llvmpipe thread
// included): on a machine shared with other work the wall time grows with the load, the CPU
// time hardly does, and on an idle one a frame takes at most that long (nothing waits for
// anything but the frame's own threads), so cpu_ms <= 1/60 s is the load-independent test.
//   bench_boids [--quick] [--out-dir DIR] [--frames N]
#include "boids.h"
#include "backend.hpp"
#include "bench_args.hpp"

#include <GL/gl.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kStep = 1.0 / 60.0, kBudgetMs = 1000.0 / 60.0, kPi = 3.14159265358979323846;
constexpr int kWidth = 320, kHeight = 200, kWarmup = 120, kSides = 16;

// What boids.c's draw() draws for view=flock: the same calls in the same order.
void draw(const gt_flock &f) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, f.width, 0, f.height, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.08f, 0.16f, 0.24f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < GT_BOIDS_OBSTACLES; ++k)
        for (int s = 0; s < kSides; ++s) {
            const double *o = f.obstacle[k], a0 = 2 * kPi * s / kSides,
                         a1 = 2 * kPi * (s + 1) / kSides;
            glColor4d(0.45, 0.45, 0.5, 1.0);
            glVertex2d(o[0], o[1]);
            glVertex2d(o[0] + o[2] * std::cos(a0), o[1] + o[2] * std::sin(a0));
            glVertex2d(o[0] + o[2] * std::cos(a1), o[1] + o[2] * std::sin(a1));
        }
    for (int i = 0; i < f.count; ++i) {
        const double *p = f.position[i], *v = f.velocity[i], s = std::hypot(v[0], v[1]);
        const double fx = v[0] / s, fy = v[1] / s, nx = -fy, ny = fx;
        glColor4d(1.0, 0.85, 0.3, 1.0);
        glVertex2d(p[0] + 0.28 * fx, p[1] + 0.28 * fy);
        glVertex2d(p[0] - 0.14 * fx - 0.1 * nx, p[1] - 0.14 * fy - 0.1 * ny);
        glVertex2d(p[0] - 0.14 * fx + 0.1 * nx, p[1] - 0.14 * fy + 0.1 * ny);
    }
    glEnd();
    glFinish();
}

double ms(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}
double cpu_ms() { // this process, all threads
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

} // namespace

int main(int argc, char **argv) {
    bool quick = false;
    std::string out = GT_BENCH_RESULTS;
    int frames = 300;
    for (int k = 1; k < argc; ++k) {
        if (!std::strcmp(argv[k], "--quick"))
            quick = true, frames = 3;
        else if (!std::strcmp(argv[k], "--out-dir") && k + 1 < argc)
            out = argv[++k];
        else if (!std::strcmp(argv[k], "--frames") && k + 1 < argc)
            frames = gt::bench::parse_count(argv[++k], "bench_boids", "--frames");
        else {
            std::fprintf(stderr,
                         "bench_boids: %s: unknown argument (use --quick, --out-dir DIR, "
                         "--frames N)\n",
                         argv[k]);
            return 2;
        }
    }
    std::vector<int> counts = {160,  320,  640,  960,  1280, 1920,        2560,
                               3200, 3840, 4480, 5120, 7680, GT_BOIDS_MAX};
    if (quick) counts = {160, 320};
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    const std::string path = out + "/boids.csv";
    FILE *csv = std::fopen(path.c_str(), "w");
    if (!csv) {
        std::fprintf(stderr, "bench_boids: cannot write %s: %s\n", path.c_str(),
                     std::strerror(errno));
        return 1;
    }
    auto context = gt::make_egl_context(false);
    context->resize(kWidth, kHeight);
    glViewport(0, 0, kWidth, kHeight);
    const char *threads = std::getenv("LP_NUM_THREADS");
    const std::string renderer = reinterpret_cast<const char *>(glGetString(GL_RENDERER));
    std::fprintf(csv, "renderer,lp_num_threads,cpus,boids,frames,step_ms,draw_ms,frame_ms,fps,"
                      "at_60_fps,cpu_ms,at_60_fps_cpu\n");
    int best = 0, best_cpu = 0;
    for (int n : counts) {
        auto flock = std::make_unique<gt_flock>();
        gt_flock_init(flock.get(), n, 1986);
        for (int s = 0; s < kWarmup; ++s)
            gt_flock_step(flock.get(), kStep);
        draw(*flock); // the first draw compiles llvmpipe's shaders: not a frame's cost
        double step_ms = 0, draw_ms = 0;
        const double cpu0 = cpu_ms();
        for (int f = 0; f < frames; ++f) {
            const auto t0 = Clock::now();
            gt_flock_step(flock.get(), kStep);
            const auto t1 = Clock::now();
            draw(*flock);
            const auto t2 = Clock::now();
            step_ms += ms(t0, t1), draw_ms += ms(t1, t2);
        }
        const double cpu = (cpu_ms() - cpu0) / frames;
        step_ms /= frames, draw_ms /= frames;
        const double frame_ms = step_ms + draw_ms;
        const bool ok = frame_ms <= kBudgetMs, ok_cpu = cpu <= kBudgetMs;
        if (ok && n > best) best = n;
        if (ok_cpu && n > best_cpu) best_cpu = n;
        std::fprintf(csv, "\"%s\",%s,%u,%d,%d,%.4f,%.4f,%.4f,%.1f,%s,%.4f,%s\n", renderer.c_str(),
                     threads ? threads : "default", std::thread::hardware_concurrency(), n, frames,
                     step_ms, draw_ms, frame_ms, 1000.0 / frame_ms, ok ? "yes" : "no", cpu,
                     ok_cpu ? "yes" : "no");
        std::printf(
            "bench_boids: %5d boids: step %.3f ms + draw %.3f ms = %.3f ms wall (%.0f fps), "
            "%.3f ms CPU\n",
            n, step_ms, draw_ms, frame_ms, 1000.0 / frame_ms, cpu);
    }
    std::fclose(csv);
    std::printf("bench_boids: %s; the largest flock at 60 fps: %d boids by wall time, %d by CPU "
                "time (%s)\n",
                renderer.c_str(), best, best_cpu, path.c_str());
    return 0;
}
