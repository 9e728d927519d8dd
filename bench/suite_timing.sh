#!/usr/bin/env bash
# Suite timing and error, per demo, backend and driver, and the suite run against the naive way
# of running the same checks. Writes under OUT (default bench/results):
#   suite_raw.csv   every variant of every repetition (the demos' report.csv rows), + rep, process_ms
#   suite.csv       per demo x backend x driver: median process wall time, median render /
#                   reference / verify ms per variant, worst error
#   suite.{png,svg} render time per variant against worst error, one dot each (bench/plot.py)
#   naive.csv       way,rep,ms,processes,variants,mismatches: in each repetition, interleaved,
#                   the wall time of every demo variant run three ways (llvmpipe, EGL):
#                     suite: one process per demo, --all-variants (what ./gltexlab run does)
#                     per-variant --verify: one process per variant, reference and golden checks
#                     per-variant render + idiff: one process per variant that only renders, then
#                       OpenImageIO's idiff of the PNG against its golden image (no reference)
#   naive.{png,svg} those wall times (bench/plot.py)
# usage: bench/suite_timing.sh [--quick] [--out DIR] [--build DIR] [REPS]   (after the build)
#   --quick: one repetition, llvmpipe and EGL only, the first demo and at most 2 of its variants
#            (for the test that the outputs are well formed; no timing is asserted)
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/python.sh
reps=5 res=bench/results build=build drivers="llvmpipe softpipe" backends="egl osmesa" quick=0
while [ $# -gt 0 ]; do
  case $1 in
    --quick) reps=1 drivers=llvmpipe backends=egl quick=1 ;;
    --out) res=$2; shift ;;
    --build) build=$2; shift ;;
    [0-9]*) reps=$1 ;;
    *) echo "suite_timing.sh: unknown argument $1 (use --quick, --out DIR, --build DIR, REPS)" >&2; exit 2 ;;
  esac
  shift
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$res"
demos=$(grep -Ev '^[[:space:]]*(#|$)' demos/demos.txt)
max_variants=1000000
if [ "$quick" = 1 ]; then demos=$(echo "$demos" | head -1) max_variants=2; fi
ms_now() { echo $(($(date +%s%N) / 1000000)); }

raw=$res/suite_raw.csv
echo "demo,variant,backend,renderer,pass,max_error,mean_error,psnr_db,outside,golden,render_ms,reference_ms,verify_ms,file,reason,rep,process_ms" >"$raw"
for driver in $drivers; do
  for backend in $backends; do
    for d in $demos; do
      for rep in $(seq "$reps"); do
        printf '\r\033[Ksuite_timing: %s %s %s rep %d/%d' "$d" "$backend" "$driver" "$rep" "$reps" >&2
        rm -rf "$tmp/$d"
        t0=$(ms_now)
        GALLIUM_DRIVER=$driver "$build"/demos/"$d" --headless --all-variants --backend "$backend" \
          --out-dir "$tmp/$d" --references "reference_images/$d" >/dev/null
        ms=$(($(ms_now) - t0))
        tail -n +2 "$tmp/$d/report.csv" | sed "s/\$/,$rep,$ms/" >>"$raw"
        if [ "$driver.$backend" = llvmpipe.egl ]; then # the variant list for the naive way
          mkdir -p "$tmp/list/$d" && cp "$tmp/$d/report.csv" "$tmp/list/$d/report.csv"
        fi
      done
    done
  done
done

# Medians per configuration (sort + pick the middle), worst error over all its variants. The
# report's fields may be quoted (RFC 4180) but the numeric ones never hold commas; the reason
# (field 15) is last before rep and process_ms, so count those from the end.
{
  echo "demo,backend,renderer,variants,process_ms_median,render_ms_median,reference_ms_median,verify_ms_median,max_error"
  tail -n +2 "$raw" | cut -d, -f1,3,4 | sort -u | while IFS=, read -r d b r; do
    rows=$(awk -F, -v d="$d" -v b="$b" -v r="$r" '$1==d && $3==b && $4==r' "$raw")
    med() { echo "$rows" | cut -d, -f"$1" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
    n=$(echo "$rows" | awk -F, '$(NF-1)==1' | wc -l)
    proc=$(echo "$rows" | awk -F, '{print $(NF-1)","$NF}' | sort -u | cut -d, -f2 | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
    worst=$(echo "$rows" | cut -d, -f6 | sort -g | tail -1)
    echo "$d,$b,$r,$n,$proc,$(med 11),$(med 12),$(med 13),$worst"
  done
} >"$res/suite.csv"

# The naive way against the suite, in the same run: the variants each demo's own report names
# (its variant label "a=x b=y" gives the --set arguments, its stem the golden image).
naive=$res/naive.csv
echo "way,rep,ms,processes,variants,mismatches" >"$naive"
export GALLIUM_DRIVER=llvmpipe
for rep in $(seq "$reps"); do
  printf '\r\033[Ksuite_timing: naive vs suite, rep %d/%d' "$rep" "$reps" >&2
  # suite
  t0=$(ms_now) n=0 procs=0 bad=0
  for d in $demos; do
    rm -rf "$tmp/suite/$d"
    "$build"/demos/"$d" --headless --all-variants --out-dir "$tmp/suite/$d" \
      --references "reference_images/$d" >/dev/null || bad=$((bad + 1))
    procs=$((procs + 1))
    n=$((n + $(tail -n +2 "$tmp/suite/$d/report.csv" | wc -l)))
  done
  echo "suite (--all-variants),$rep,$(($(ms_now) - t0)),$procs,$n,$bad" >>"$naive"
  # one process per variant, --verify; then render only + idiff
  for way in verify idiff; do
    t0=$(ms_now) n=0 procs=0 bad=0
    for d in $demos; do
      mkdir -p "$tmp/$way/$d"
      while IFS=$'\t' read -r label stem; do
        sets=()
        for a in $label; do sets+=(--set "$a"); done
        if [ "$way" = verify ]; then
          "$build"/demos/"$d" --headless "${sets[@]}" --verify --references "reference_images/$d" \
            --out "$tmp/$way/$d/$stem.png" >/dev/null || bad=$((bad + 1))
          procs=$((procs + 1))
        else
          "$build"/demos/"$d" --headless "${sets[@]}" --out "$tmp/$way/$d/$stem.png" >/dev/null ||
            bad=$((bad + 1))
          idiff -q "$tmp/$way/$d/$stem.png" "reference_images/$d/$stem.png" >/dev/null 2>&1 ||
            bad=$((bad + 1))
          procs=$((procs + 2))
        fi
        n=$((n + 1))
      done < <("$python" -c 'import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))[: int(sys.argv[2])]
for r in rows: print(r["variant"] + "\t" + r["stem"])' "$tmp/list/$d/report.csv" "$max_variants")
    done
    if [ "$way" = verify ]; then name="per-variant process --verify"; else name="per-variant render + idiff"; fi
    echo "$name,$rep,$(($(ms_now) - t0)),$procs,$n,$bad" >>"$naive"
  done
done
echo >&2
"$python" bench/plot.py suite "$res" >/dev/null
if command -v column >/dev/null; then column -s, -t "$res/suite.csv"; else cat "$res/suite.csv"; fi
"$python" - "$naive" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
ways = list(dict.fromkeys(r["way"] for r in rows))
suite = {r["rep"]: float(r["ms"]) for r in rows if r["way"] == ways[0]}
for w in ways:
    ms = [float(r["ms"]) for r in rows if r["way"] == w]
    ratio = [float(r["ms"]) / suite[r["rep"]] for r in rows if r["way"] == w]
    r0 = next(r for r in rows if r["way"] == w)
    print(f"{w:30s} {statistics.median(ms):8.0f} ms median (min {min(ms):.0f}, max {max(ms):.0f}), "
          f"{statistics.median(ratio):5.2f} x the suite; {r0['processes']} processes, "
          f"{r0['variants']} variants, {r0['mismatches']} failed")
PY
[ "$quick" = 0 ] || echo "(--quick: the naive ways ran $max_variants variants, the suite all: not comparable)"
echo "wrote $res/suite.csv, suite_raw.csv, suite.png/.svg, naive.csv, naive.png/.svg"
