#!/usr/bin/env bash
# Frames per second of every demo in a window (Xvfb, llvmpipe), 640x480: each demo runs
# --frames N --frame-times (every frame drawn, swap interval 0; the time of a frame is swap to
# swap, after glFinish), R repetitions interleaved across the demos. Writes under OUT (default
# bench/results):
#   window_frames.csv  demo,rep,frame,width,height,ms   every frame
#   window_fps.csv     demo,reps,frames,ms_median,ms_p10,ms_p90,fps_median,fps_rep_min,fps_rep_max,
#                      lp_threads,load_start,load_end
# The first W frames of each run are dropped (llvmpipe compiles its shader variants then).
# usage: bench/window_fps.sh [--quick] [--out DIR] [--build DIR] [--frames N] [REPS]
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/python.sh
reps=3 res=bench/results build=build frames=120 warmup=10 quick=0
while [ $# -gt 0 ]; do
  case $1 in
    --quick) reps=1 frames=12 warmup=2 quick=1 ;;
    --out) res=$2; shift ;;
    --build) build=$2; shift ;;
    --frames) frames=$2; shift ;;
    [0-9]*) reps=$1 ;;
    *) echo "window_fps.sh: unknown argument $1 (use --quick, --out DIR, --build DIR, --frames N, REPS)" >&2; exit 2 ;;
  esac
  shift
done
command -v xvfb-run >/dev/null || { echo "window_fps.sh: needs xvfb-run (Debian: xvfb)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$res"
demos=$(grep -Ev '^[[:space:]]*(#|$)' demos/demos.txt)
[ "$quick" = 0 ] || demos=$(echo "$demos" | head -1)
load() { cut -d' ' -f1 /proc/loadavg; }
load_start=$(load)
export GALLIUM_DRIVER=llvmpipe
raw=$res/window_frames.csv
echo "demo,rep,frame,width,height,ms" >"$raw"
for rep in $(seq "$reps"); do
  for d in $demos; do
    printf '\r\033[Kwindow_fps: %s rep %d/%d' "$d" "$rep" "$reps" >&2
    xvfb-run -a -s "-screen 0 800x600x24" "$build"/demos/"$d" --size 640x480 --frames "$frames" \
      --frame-times "$tmp/$d.csv" >/dev/null 2>"$tmp/$d.err" ||
      { echo "window_fps.sh: $d failed: $(tail -1 "$tmp/$d.err")" >&2; exit 1; }
    tail -n +2 "$tmp/$d.csv" | awk -F, -v rep="$rep" -v w="$warmup" 'BEGIN{OFS=","} $2 > w {print $1, rep, $2, $3, $4, $5}' >>"$raw"
  done
done
echo >&2
"$python" - "$raw" "$res/window_fps.csv" "${LP_NUM_THREADS:-default}" "$load_start" "$(load)" <<'PY'
import csv, statistics, sys
raw, out, threads, l0, l1 = sys.argv[1:]
rows = list(csv.DictReader(open(raw, newline="")))
demos = list(dict.fromkeys(r["demo"] for r in rows))
with open(out, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["demo", "reps", "frames", "ms_median", "ms_p10", "ms_p90", "fps_median",
                "fps_rep_min", "fps_rep_max", "lp_threads", "load_start", "load_end"])
    for d in demos:
        ms = sorted(float(r["ms"]) for r in rows if r["demo"] == d)
        reps = sorted(set(r["rep"] for r in rows if r["demo"] == d))
        per_rep = [1e3 / statistics.median(float(r["ms"]) for r in rows if r["demo"] == d and r["rep"] == k) for k in reps]
        q = lambda p: ms[min(len(ms) - 1, int(p * len(ms)))]
        med = statistics.median(ms)
        w.writerow([d, len(reps), len(ms), f"{med:.2f}", f"{q(0.1):.2f}", f"{q(0.9):.2f}",
                    f"{1e3 / med:.1f}", f"{min(per_rep):.1f}", f"{max(per_rep):.1f}", threads, l0, l1])
        print(f"{d:20s} {1e3 / med:7.1f} fps median ({med:.2f} ms; p10 {q(0.1):.2f}, p90 {q(0.9):.2f}; "
              f"per repetition {min(per_rep):.1f}-{max(per_rep):.1f} fps)")
PY
echo "wrote $res/window_frames.csv, $res/window_fps.csv (load average $load_start -> $(load))"
