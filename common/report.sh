#!/usr/bin/env bash
# Collects the per-demo report.csv files under OUT into OUT/report.md (a table) and
# OUT/index.html (a gallery: every variant's render, and diff and mask where it failed).
# usage: report.sh OUT "demo1 demo2 ..."
set -euo pipefail
out=$1
demos=$2

{
  echo "# gltexlab run"
  echo
  echo "| demo | variant | backend | renderer | result | max error /255 | mean error | PSNR dB | outside | golden | render ms |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|"
  for d in $demos; do
    [ -f "$out/$d/report.csv" ] || { echo "| $d | (no report: the demo did not run) |||||||||" ; continue; }
    tail -n +2 "$out/$d/report.csv" | awk -F, '{printf "| %s | %s | %s | %s | %s | %.2f | %.3f | %.1f | %s | %s | %.1f |\n", $1,$2,$3,$4,$5,$6,$7,$8,$9,$10,$11}'
  done
} >"$out/report.md"

{
  cat <<'HTML'
<!doctype html><html><head><meta charset="utf-8"><title>gltexlab gallery</title>
<style>body{font-family:sans-serif;background:#222;color:#eee}figure{display:inline-block;margin:6px;
vertical-align:top}img{image-rendering:pixelated;width:256px;border:1px solid #555}
.fail{color:#f66}.pass{color:#6f6}figcaption{font-size:12px;max-width:256px}</style></head><body>
<h1>gltexlab gallery</h1>
HTML
  for d in $demos; do
    echo "<h2>$d</h2>"
    [ -f "$out/$d/report.csv" ] || { echo "<p class=fail>no report: the demo did not run</p>"; continue; }
    tail -n +2 "$out/$d/report.csv" | while IFS=, read -r _ variant _ _ result maxe _ _ outside golden _ _ _ stem _reason; do
      cls=pass; [ "$result" = pass ] || cls=fail
      echo "<figure><img src=\"$d/$stem.png\"><figcaption class=$cls>$variant: $result, max $maxe/255, golden $golden</figcaption></figure>"
      if [ -f "$out/$d/$stem.diff.png" ]; then
        echo "<figure><img src=\"$d/$stem.diff.png\"><figcaption class=fail>|render - ideal| x16</figcaption></figure>"
        echo "<figure><img src=\"$d/$stem.mask.png\"><figcaption class=fail>red: outside the bound ($outside px)</figcaption></figure>"
      fi
    done
  done
  echo "</body></html>"
} >"$out/index.html"
