#!/usr/bin/env bash
# A demo at another framebuffer size: every variant inside the reference's bounds (no golden
# image: those are at the default size), except the variants named as a Mesa defect's expected
# failures (docs/mesa_defects.md), which must fail: the verifier still catches the defect.
# usage: demo_size_test.sh DEMO_EXE WxH OUT_DIR [EXPECTED_FAILING_STEM...]
set -uo pipefail
exe=$1 size=$2 out=$3
shift 3
rm -rf "$out"
mkdir -p "$(dirname "$out")"
"$exe" --headless --all-variants --size "$size" --no-golden --out-dir "$out" >"$out.log" 2>&1
rc=$?
if [ ! -f "$out/report.csv" ]; then
  echo "FAIL: no report.csv (exit status $rc)"; cat "$out.log"; exit 1
fi
status=0
rows=0
# Columns up to stem (14) hold no commas; the reason after them may.
while IFS=, read -r _ variant _ _ result _ _ _ _ _ _ _ _ stem _; do
  rows=$((rows + 1))
  expected=pass
  for s in "$@"; do [ "$s" = "$stem" ] && expected=FAIL; done
  if [ "$result" != "$expected" ]; then
    echo "FAIL: $variant at $size: $result, expected $expected"
    status=1
  fi
done < <(tail -n +2 "$out/report.csv")
for s in "$@"; do
  grep -q ",$s," "$out/report.csv" || { echo "FAIL: no variant $s"; status=1; }
done
[ "$rows" -gt 0 ] || { echo "FAIL: no variant rendered"; status=1; }
[ "$status" = 0 ] && echo "ok: $rows variants at $size${1:+, expected failures: $*}"
[ "$status" = 0 ] || cat "$out.log"
exit "$status"
