#!/usr/bin/env bash
# Changing any wrap or filter token in a demo's GL calls, and not in its reference, must make
# the demo's snapshot test fail. For every pair FROM -> TO within a class (wrap modes; mag
# filters; min filters), the shim rewrites the demo's glTexParameter calls and the demo's
# --all-variants run must then fail verification. A pair whose FROM token the demo never
# passes changes nothing and is reported as unused, not as caught.
# MIN_FILTER NEAREST <-> LINEAR is not a state a magnified scene covers (GL: lambda <= c
# uses the mag filter), so MIN pairs go to the mipmapped filters, which sample levels these
# demos do not have: the texture becomes incomplete and must be caught as well.
# usage: token_swap_test.sh SHIM.so DEMO_EXE WORKDIR
set -uo pipefail
shim=$1 exe=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
name=$(basename "$exe")
wraps="0x2901 0x8370 0x812F 0x812D 0x2900" # REPEAT MIRRORED_REPEAT CLAMP_TO_EDGE CLAMP_TO_BORDER CLAMP
filters="0x2600 0x2601"                    # NEAREST LINEAR
mipmapped="0x2700 0x2701 0x2702 0x2703"    # NEAREST_MIPMAP_NEAREST LINEAR_MIPMAP_NEAREST ...
caught=0 missed=0 unused=0 k=0

try() { # try CLASS FROM TO
  k=$((k + 1))
  GT_SWAP="$1 $2 $3" GT_SWAP_LOG="$work/swaps" LD_PRELOAD="$shim" \
    "$exe" --headless --all-variants --out-dir "$work/$k" --references "$work/none" >"$work/log" 2>&1
  local rc=$?
  local swaps; swaps=$(cat "$work/swaps" 2>/dev/null || echo 0)
  if [ "$swaps" -eq 0 ]; then
    unused=$((unused + 1))
  elif [ $rc -eq 1 ] && grep -q 'pixels outside the bound' "$work/log"; then
    caught=$((caught + 1))
    echo "caught  $1 $2 -> $3: $(grep -c 'pixels outside the bound' "$work/log") variants fail the reference"
  else
    missed=$((missed + 1))
    echo "MISSED  $1 $2 -> $3 (rc $rc, $swaps calls changed):"; cat "$work/log"
  fi
}

for from in $wraps; do for to in $wraps; do [ "$from" = "$to" ] || try WRAP "$from" "$to"; done; done
for from in $filters; do for to in $filters; do [ "$from" = "$to" ] || try MAG "$from" "$to"; done; done
for from in $filters; do for to in $mipmapped; do try MIN "$from" "$to"; done; done

echo "$name: $caught token changes caught, $unused unused by the demo, $missed missed"
echo "$caught passed, $missed failed"
[ $missed -eq 0 ] && [ $caught -gt 0 ]
