#!/usr/bin/env bash
# Bad input gets a one-line error naming the option or file and the reason, a non-zero exit
# and no crash; golden images already written survive a failed --update-references.
# Runs on every demo: the option names and values come from its --describe.
# usage: cli_test.sh DEMO_EXE WORKDIR
set -uo pipefail
exe=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
failures=0 passes=0
# "<tab>name [K]: v1 v2 ..." lines; number options read "lo .. hi step s; verified a b".
describe=$("$exe" --describe)
options=$(echo "$describe" | sed -n 's/^\t\([^ ]*\) \[.\]:.*/\1/p')
first=$(echo "$options" | head -1)
first_values=$(echo "$describe" | sed -n "s/^\t$first \[.\]: //p" | head -1)
case $first_values in *" .. "*) number=1 ;; *) number=0 ;; esac
option_list=$(echo "$options" | paste -sd, | sed 's/,/, /g')
variants=$("$exe" --headless --all-variants --out-dir "$work/count" --references "$work/none" 2>/dev/null | sed -n 's|^[^ ]* *[0-9]*/\([0-9]*\) .*|\1|p')

# expect RC PATTERN -- ARGS...: exit status RC and one line on stderr matching PATTERN
expect() {
  local want_rc=$1 pattern=$2; shift 3
  "$exe" "$@" >"$work/out" 2>"$work/err"
  local rc=$?
  local lines; lines=$(wc -l <"$work/err")
  if [ "$rc" -ne "$want_rc" ] || ! grep -qE -- "$pattern" "$work/err" || [ "$lines" -ne 1 ]; then
    echo "FAIL: $* -> rc $rc (want $want_rc), stderr ($lines lines):"; cat "$work/err"; failures=$((failures + 1))
  else
    echo "ok: $* -> $(cat "$work/err")"; passes=$((passes + 1))
  fi
}

expect 2 '--bogus: unknown option; valid: ' -- --bogus
if [ -n "$first" ]; then
  if [ $number = 1 ]; then
    expect 2 "'foo' is not a value of $first; valid: a number from " -- --headless --set "$first=foo"
  else
    expect 2 "'foo' is not a value of $first; valid: $(echo "$first_values" | sed 's/ /, /g')\$" -- --headless --set "$first=foo"
  fi
  expect 2 "has no option 'nope'; options: $option_list\$" -- --headless --set nope=1
  expect 2 'expected NAME=VALUE' -- --headless --set "$first"
  # A line break in an argument is escaped: the error stays one line.
  expect 2 "'x\\\\x0ay' is not a value of $first" -- --headless --set "$first=x"$'\n'"y"
fi
expect 2 "--size 0x5: width '0': expected a whole number from 1 to 16384" -- --headless --size 0x5
expect 2 '--size 12: expected WxH' -- --headless --size 12
expect 2 '--backend vulkan: valid: egl, osmesa' -- --headless --backend vulkan
expect 2 '--out a.jpg: the file name must end in .png' -- --headless --out a.jpg
expect 2 '--frames: needs a value' -- --headless --frames
expect 2 "--frames 'x': expected a whole number" -- --headless --frames x
expect 2 '--all-variants needs --out-dir' -- --headless --all-variants
expect 1 '/nonexistent-dir/x.png: ' -- --headless --out /nonexistent-dir/x.png
env -u DISPLAY "$exe" --size 8x8 >"$work/out" 2>"$work/err"
if [ $? -eq 1 ] && grep -q 'cannot open a window' "$work/err"; then echo "ok: no DISPLAY -> $(tail -1 "$work/err")"; passes=$((passes + 1))
else echo "FAIL: window without DISPLAY:"; cat "$work/err"; failures=$((failures + 1)); fi

# A failing render must not replace golden images: draw the first option's second value
# where the first is declared (every variant whose first option has its first value fails).
mkdir -p "$work/golden"
"$exe" --headless --all-variants --out-dir "$work/render" --references "$work/golden" --update-references >/dev/null
cp -r "$work/golden" "$work/golden.before"
if [ -n "$first" ]; then
  second=$(echo "$first_values" | sed 's/.*verified //' | awk '{print $2}')
  "$exe" --headless --all-variants --out-dir "$work/render2" --references "$work/golden" \
    --update-references --mutate-gl "$first=$second" >"$work/out" 2>&1
  rc=$?
  if [ $rc -ne 0 ] && diff -r "$work/golden" "$work/golden.before" >/dev/null &&
     grep -q 'golden not updated' "$work/out"; then
    echo "ok: failing renders left the golden images untouched (rc $rc)"; passes=$((passes + 1))
  else
    echo "FAIL: a failing --update-references changed golden images or passed (rc $rc):"; cat "$work/out"
    failures=$((failures + 1))
  fi
fi
# A corrupt golden image is reported by name; the other variants are still checked.
cp -r "$work/golden.before" "$work/corrupt"
stem=$(head -2 "$work/render/report.csv" | tail -1 | awk -F, '{print $14}')
label=$(head -2 "$work/render/report.csv" | tail -1 | awk -F, '{print $2}')
echo "not a png" >"$work/corrupt/$stem.png"
"$exe" --headless --all-variants --out-dir "$work/render3" --references "$work/corrupt" >"$work/out" 2>&1
rc=$?
# Variants a Mesa defect makes fail on this driver (expected_failures.txt) fail here too.
defects=$(awk -v d="$(basename "$exe")" -v r="${GALLIUM_DRIVER:-llvmpipe}" -v s="$stem" \
  '$1 == d && $2 == r && $3 != s' "$(dirname "$0")/expected_failures.txt" | wc -l)
if [ $rc -eq 1 ] && grep -qF "FAIL $label: golden: unreadable: " "$work/out" && grep -qF "$stem.png" "$work/out" &&
   grep -qE " $((variants - 1 - defects))/$variants +pass" "$work/out"; then
  echo "ok: corrupt golden -> $(grep 'unreadable' "$work/out")"; passes=$((passes + 1))
else
  echo "FAIL: corrupt golden image (rc $rc):"; cat "$work/out"; failures=$((failures + 1))
fi
[ -z "$(find "$work/golden" -name '*.tmp*')" ] || { echo "FAIL: temporary files left behind"; failures=$((failures + 1)); }

echo "$passes passed, $failures failed"
[ $failures -eq 0 ]
