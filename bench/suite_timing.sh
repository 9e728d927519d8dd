#!/usr/bin/env bash
# Suite timing and error, per demo, backend and driver: runs every demo's --all-variants REPS
# times and writes
#   bench/results/suite_raw.csv   every variant of every repetition (from the demos' report.csv)
#   bench/results/suite.csv       per demo x backend x driver: median process wall time, median
#                                 render / reference / verify ms per variant, worst error
#   bench/results/suite.svg       render time per variant against worst error, one dot each
# usage: bench/suite_timing.sh [REPS]   (after ./gltexlab run has built everything)
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-5}
res=bench/results
tmp=$(mktemp -d)
mkdir -p "$res"
demos=$(grep -Ev '^[[:space:]]*(#|$)' demos/demos.txt)
raw=$res/suite_raw.csv
echo "demo,variant,backend,renderer,pass,max_error,mean_error,psnr_db,outside,golden,render_ms,reference_ms,verify_ms,file,rep,process_ms" >"$raw"
for driver in llvmpipe softpipe; do
  for backend in egl osmesa; do
    for d in $demos; do
      for rep in $(seq "$reps"); do
        printf '\r%-14s %-7s %-9s rep %d/%d ' "$d" "$backend" "$driver" "$rep" "$reps" >&2
        t0=$(date +%s%N)
        GALLIUM_DRIVER=$driver build/demos/"$d" --headless --all-variants --backend "$backend" \
          --out-dir "$tmp/$d" --references "reference_images/$d" >/dev/null
        ms=$((($(date +%s%N) - t0) / 1000000))
        tail -n +2 "$tmp/$d/report.csv" | sed "s/\$/,$rep,$ms/" >>"$raw"
      done
    done
  done
done
echo >&2
rm -rf "$tmp"

# Medians per configuration (sort + pick the middle), worst error over all its variants.
{
  echo "demo,backend,renderer,variants,process_ms_median,render_ms_median,reference_ms_median,verify_ms_median,max_error"
  tail -n +2 "$raw" | cut -d, -f1,3,4 | sort -u | while IFS=, read -r d b r; do
    rows=$(awk -F, -v d="$d" -v b="$b" -v r="$r" '$1==d && $3==b && $4==r' "$raw")
    med() { echo "$rows" | cut -d, -f"$1" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
    n=$(echo "$rows" | awk -F, '$15==1' | wc -l)
    proc=$(echo "$rows" | awk -F, '{print $15","$16}' | sort -u | cut -d, -f2 | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
    worst=$(echo "$rows" | cut -d, -f6 | sort -g | tail -1)
    echo "$d,$b,$r,$n,$proc,$(med 11),$(med 12),$(med 13),$worst"
  done
} >"$res/suite.csv"

# A scatter plot: x = median render ms per variant, y = worst error /255; one dot per variant
# and configuration, colored by driver, shaped by backend.
awk -F, 'NR > 1 { key = $1 "|" $2 "|" $3 "|" $4; n[key]++; t[key, n[key]] = $11; e[key] = $6 > e[key] ? $6 : e[key] }
END {
  W = 720; H = 420; L = 70; B = 50; xmax = 0; ymax = 1
  for (k in n) { m = n[k]; for (i = 1; i <= m; i++) v[i] = t[k, i]
    for (i = 2; i <= m; i++) for (j = i; j > 1 && v[j-1] > v[j]; j--) { s = v[j]; v[j] = v[j-1]; v[j-1] = s }
    med[k] = v[int((m + 1) / 2)]; if (med[k] > xmax) xmax = med[k]; if (e[k] > ymax) ymax = e[k] }
  xmax *= 1.1; ymax *= 1.1
  printf "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" font-family=\"sans-serif\" font-size=\"12\">\n", W, H
  printf "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
  printf "<text x=\"%d\" y=\"20\" font-size=\"14\">gltexlab: render time per variant vs worst error (median of reps)</text>\n", L
  printf "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"black\"/>\n", L, H - B, W - 20, H - B
  printf "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"40\" stroke=\"black\"/>\n", L, H - B, L
  for (i = 0; i <= 5; i++) { x = L + i / 5 * (W - 20 - L); y = H - B - i / 5 * (H - B - 40)
    printf "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">%.1f</text>\n", x, H - B + 16, i / 5 * xmax
    printf "<text x=\"%d\" y=\"%d\" text-anchor=\"end\">%.2f</text>\n", L - 6, y + 4, i / 5 * ymax }
  printf "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">render ms per variant</text>\n", (L + W) / 2, H - 12
  printf "<text x=\"16\" y=\"%d\" transform=\"rotate(-90 16 %d)\" text-anchor=\"middle\">max error /255</text>\n", H / 2, H / 2
  for (k in n) { split(k, p, "|"); x = L + med[k] / xmax * (W - 20 - L); y = H - B - e[k] / ymax * (H - B - 40)
    c = p[4] == "softpipe" ? "#d62728" : "#1f77b4"
    if (p[3] == "egl") printf "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" fill=\"%s\" fill-opacity=\"0.6\"><title>%s %s %s %s</title></circle>\n", x, y, c, p[1], p[2], p[3], p[4]
    else printf "<rect x=\"%.1f\" y=\"%.1f\" width=\"9\" height=\"9\" fill=\"none\" stroke=\"%s\"><title>%s %s %s %s</title></rect>\n", x - 4.5, y - 4.5, c, p[1], p[2], p[3], p[4] }
  printf "<text x=\"%d\" y=\"58\" fill=\"#1f77b4\">llvmpipe</text><text x=\"%d\" y=\"74\" fill=\"#d62728\">softpipe</text>\n", W - 150, W - 150
  printf "<text x=\"%d\" y=\"90\">dot: egl, square: osmesa</text>\n</svg>\n", W - 150
}' "$raw" >"$res/suite.svg"
column -s, -t "$res/suite.csv"
echo "wrote $res/suite.csv, $res/suite_raw.csv, $res/suite.svg"
