#!/usr/bin/env bash
# A demo's snapshot run on a driver with known Mesa defects (expected_failures.txt): runs
# DEMO_EXE ARGS (an --all-variants run with --out-dir), then requires of its report.csv that
# each variant listed for the demo and $GALLIUM_DRIVER fails with pixels outside the bounds
# and every other variant passes.
# usage: expect_failures.sh LIST DEMO_EXE ARGS...
set -uo pipefail
list=$1 exe=$2
shift 2
"$exe" "$@"
out='' prev=''
for a in "$@"; do [ "$prev" = --out-dir ] && out=$a; prev=$a; done
name=$(basename "$exe") driver=${GALLIUM_DRIVER:-llvmpipe}
expected=$(awk -v d="$name" -v r="$driver" '$1 == d && $2 == r { print $3 }' "$list")
bad=0
# report.csv: demo,variant,backend,renderer,result,max_error,mean_error,psnr_db,outside,golden,
# render_ms,reference_ms,verify_ms,stem,reason (labels never hold commas; the reason is last).
while IFS=, read -r _ variant _ _ result _ _ _ outside _ _ _ _ stem _; do
  if echo "$expected" | grep -qx "$stem"; then
    if [ "$result" = FAIL ] && [ "$outside" -gt 0 ]; then
      echo "expected failure: $variant, $outside pixels outside the bounds (a Mesa defect)"
    else
      echo "UNEXPECTED PASS: $variant is listed in $list as a Mesa defect on $driver"; bad=1
    fi
  elif [ "$result" != pass ]; then
    echo "FAIL: $variant"; bad=1
  fi
done < <(tail -n +2 "$out/report.csv")
for stem in $expected; do
  grep -q ",$stem," "$out/report.csv" || { echo "no variant $stem in $out/report.csv"; bad=1; }
done
exit $bad
