#!/usr/bin/env bash
# Every benchmark, one command (what `./gltexlab bench` runs):
#   bench/run.sh [--quick] [--out DIR] [--build DIR]
# 1. bench_filters       time against error of every way of filtering a texture, llvmpipe,
#                        softpipe and the reference (DIR/filters/: filters.csv, filters.md,
#                        filters.png/.svg, truth.csv, images/)
# 2. bench_throughput    reference vs llvmpipe vs softpipe, Mpixel/s per filter
# 3. bench_profile       how exactly the llvmpipe precision profile predicts llvmpipe
# 4. suite_timing.sh     the demos' suite run against one process per variant (same run)
# 5. bench_boids         the largest boids flock at 60 frames per second, llvmpipe on two
#                        cores (DIR/boids.csv), and the boids demo's own window, 600 frames
#                        under xvfb-run (DIR/boids_window.csv: what the window adds per frame)
# then bench/check_outputs.py: every CSV has its columns, every plot is a valid PNG and SVG.
# DIR defaults to bench/results (not tracked by git). --quick: small frames, few frames and
# rounds, a few seconds a step: for the test that the benchmarks work and their outputs are well
# formed (tests/CMakeLists.txt); its numbers mean nothing. Expects the build (./gltexlab run,
# or cmake --build build); Python 3 with matplotlib and scikit-image (Debian:
# python3-matplotlib python3-skimage); FLIP if flip_evaluator is importable (PyPI).
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/python.sh
quick=() out=bench/results build=build
while [ $# -gt 0 ]; do
  case $1 in
    --quick) quick=(--quick) ;;
    --out) out=${2:?--out needs a directory}; shift ;;
    --build) build=${2:?--build needs a directory}; shift ;;
    *) echo "bench/run.sh: unknown argument $1 (use --quick, --out DIR, --build DIR)" >&2; exit 2 ;;
  esac
  shift
done
for b in bench_filters bench_throughput bench_profile bench_boids; do
  [ -x "$build/bench/$b" ] || { echo "bench/run.sh: $build/bench/$b not built (./gltexlab run, or cmake --build $build)" >&2; exit 1; }
done
mkdir -p "$out"
t0=$(date +%s)
step() { printf '\n== bench %s (%d s so far)\n' "$1" $(($(date +%s) - t0)) >&2; }

step "1/5 filters: time against error of every filter"
"$build/bench/bench_filters" "${quick[@]}" --out-dir "$out/filters"
"$python" bench/filters_report.py "$out/filters"

step "2/5 throughput"
"$build/bench/bench_throughput" "${quick[@]}" --out-dir "$out"
"$python" bench/plot.py throughput "$out"

step "3/5 llvmpipe profile"
GALLIUM_DRIVER=llvmpipe GT_BENCH_OUT=$out "$build/bench/bench_profile" "${quick[@]}" | tail -n 3
"$python" bench/plot.py profile "$out"

step "4/5 suite against one process per variant"
bench/suite_timing.sh "${quick[@]}" --out "$out" --build "$build"
step "5/5 frames per second of every demo in a window (Xvfb)"
bench/window_fps.sh "${quick[@]}" --out "$out" --build "$build"

step "5/5 boids at 60 frames per second (llvmpipe, 2 threads, 2 cores)"
two_cores=()
command -v taskset >/dev/null && [ "$(nproc)" -ge 2 ] && two_cores=(taskset -c 0,1)
GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2 "${two_cores[@]}" "$build/bench/bench_boids" "${quick[@]}" --out-dir "$out" | tail -n 1
if [ ${#quick[@]} -eq 0 ] && command -v xvfb-run >/dev/null; then
  # The demo itself in a window (160 boids, the overlay on), animating as fast as frames come:
  # 60 frames, then 660; the difference over 600 frames leaves out start-up and init.
  window_run() {
    local t1 t2
    t1=$(date +%s.%N)
    GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2 "${two_cores[@]}" xvfb-run -a -s "-screen 0 640x480x24" \
      "$build/demos/boids" --frames "$1" >/dev/null
    t2=$(date +%s.%N)
    awk -v a="$t1" -v b="$t2" 'BEGIN { printf "%.4f", b - a }'
  }
  short=$(window_run 60) long=$(window_run 660)
  awk -v s="$short" -v l="$long" 'BEGIN { printf "boids,frames,seconds,ms_per_frame\n160,600,%.3f,%.4f\n", l - s, 1000 * (l - s) / 600 }' >"$out/boids_window.csv"
  echo "boids window: $(tail -n 1 "$out/boids_window.csv")"
fi

"$python" bench/check_outputs.py "$out"
echo "bench/run.sh: done in $(($(date +%s) - t0)) s; results in $out (table: $out/filters/filters.md)"
