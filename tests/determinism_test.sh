#!/usr/bin/env bash
# The same variant gives the same bytes: three runs on EGL (llvmpipe's default thread count,
# then LP_NUM_THREADS=1 and 2) and two on OSMesa (1 and 2 threads), each backend's renders
# byte-identical among themselves and EGL's 1-thread renders equal to OSMesa's. Every run
# renders frame 61 (--frames), so an animated demo's renders are its simulation one second in,
# 60 steps from its seed: the same steps give the same bytes on both backends and thread
# counts. Then the last variant alone must equal its render after all the others: headless
# frames start from the demo's reset(), never from the variants rendered before.
# usage: determinism_test.sh DEMO_EXE WORKDIR
set -euo pipefail
exe=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
run() { # run NAME BACKEND THREADS
  env ${3:+LP_NUM_THREADS=$3} "$exe" --headless --all-variants --frames 61 --backend "$2" --out-dir "$work/$1" \
    --references "$work/none" >"$work/$1.log" 2>&1 || true # golden images are not the point here
  [ -s "$work/$1/report.csv" ] || { echo "determinism: run $1 wrote no report:"; cat "$work/$1.log"; exit 1; }
}
same() { # same A B: every render of A equals B's
  local n=0
  for f in "$work/$1"/*.png; do
    case $f in *.diff.png | *.mask.png) continue ;; esac
    cmp -s "$f" "$work/$2/$(basename "$f")" || { echo "determinism: $(basename "$f") differs between $1 and $2"; exit 1; }
    n=$((n + 1))
  done
  [ $n -gt 0 ] || { echo "determinism: no renders in $1"; exit 1; }
  echo "determinism: $n images identical in $1 and $2"
}
run egl-default egl ""
run egl-1 egl 1
run egl-2 egl 2
run osmesa-1 osmesa 1
run osmesa-2 osmesa 2
same egl-default egl-1
same egl-default egl-2
same osmesa-1 osmesa-2
same egl-1 osmesa-1
# The last variant alone, as --set arguments from report.csv ("a=x b=y" or "default").
last=$(tail -n 1 "$work/egl-default/report.csv")
variant=$(echo "$last" | cut -d, -f2) stem=$(echo "$last" | cut -d, -f14)
sets=()
[ "$variant" = default ] || for a in $variant; do sets+=(--set "$a"); done
"$exe" --headless --frames 61 "${sets[@]}" --out "$work/alone.png" >"$work/alone.log" 2>&1 ||
  { echo "determinism: the variant '$variant' alone failed:"; cat "$work/alone.log"; exit 1; }
cmp -s "$work/alone.png" "$work/egl-default/$stem.png" ||
  { echo "determinism: '$variant' alone differs from its render after the other variants ($work/alone.png)"; exit 1; }
echo "determinism: '$variant' alone equals its render after the other variants"
