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


# ==== Fragment operations, pixel rectangles, primitives (sprites, billboards, particles, boids) ====
# Blend factors, alpha and depth functions, the depth mask, glDrawPixels' type, pixel zoom
# values, the caps these demos enable, point-sprite state and glBegin's primitive mode. One
# unswapped run records which values the demo passes (GT_SWAP_SEEN) and its renders; each
# value is then swapped to every other of its class (class names as the shim reads them:
# 7 characters at most). A swap whose renders are byte-identical to the unswapped ones
# changes nothing any image check could see (GL_DST_ALPHA where destination alpha is always
# 1): it is counted as equivalent, neither caught nor missed. Any other must fail the
# reference.
equivalent=0
# A demo may declare a swap the spec's latitude cannot tell apart, with its reason, in its
# source: "swap-equivalent: CLASS FROM TO (reason)". Only a swap no verification catches and
# whose renders differ is looked up there.
source="$(dirname "$0")/../demos/$name.c"
factors="0x0000 0x0001 0x0300 0x0301 0x0302 0x0303 0x0304 0x0305 0x0306 0x0307"
compares="0x0200 0x0201 0x0202 0x0203 0x0204 0x0205 0x0206 0x0207" # NEVER .. ALWAYS
GT_SWAP="PROBE 0 0" GT_SWAP_SEEN="$work/seen" GT_SWAP_LOG="$work/swaps" LD_PRELOAD="$shim" \
  "$exe" --headless --all-variants --out-dir "$work/base" --references "$work/none" >"$work/log" 2>&1
same_as_base() { # same_as_base DIR: every render equals the unswapped one
  local f
  for f in "$1"/*.png; do
    case $f in *.diff.png | *.mask.png | *.expected.png) continue ;; esac
    cmp -s "$f" "$work/base/$(basename "$f")" || return 1
  done
}
try_fragment() { # try_fragment CLASS FROM TO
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
  elif same_as_base "$work/$k"; then
    equivalent=$((equivalent + 1))
    echo "equivalent  $1 $2 -> $3: every render byte-identical to the unswapped one"
  elif declared=$(grep -o "swap-equivalent: $1 $2 $3 .*" "$source" 2>/dev/null) && [ -n "$declared" ]; then
    equivalent=$((equivalent + 1))
    echo "equivalent  $1 $2 -> $3: declared by the demo: ${declared#swap-equivalent: $1 $2 $3 }"
  else
    missed=$((missed + 1))
    echo "MISSED  $1 $2 -> $3 (rc $rc, $swaps calls changed):"; cat "$work/log"
  fi
  rm -rf "$work/$k"
}
others() { # others CLASS FROM: the values FROM is swapped to
  case $1 in
    BSRC | BDST) echo "$factors" ;;
    AFUNC | DFUNC) echo "$compares" ;;
    DMASK) [ "$2" = 0x0000 ] && echo 0x0001 || echo 0x0000 ;;
    PXTYPE) echo "0x1400 0x1401" ;;  # BYTE, UNSIGNED_BYTE: the same size, never a longer read
    ZOOM) echo "1 2 3 4 8 16" ;;
    CAP) echo 0 ;;                              # glEnable <-> glDisable
    PRIM) echo "0x0000 0x0001 0x0002 0x0003 0x0004 0x0005 0x0006 0x0007 0x0008 0x0009" ;; # POINTS .. POLYGON
    PSPRITE) [ "$2" = 0x0000 ] && echo 0x0001 || echo 0x0000 ;;
  esac
}
if [ -s "$work/seen" ]; then
  while read -r cls from; do
    for to in $(others "$cls" "$from"); do
      [ "$to" = "$from" ] || try_fragment "$cls" "$from" "$to"
    done
  done <"$work/seen"
fi

echo "$name: $caught token changes caught, $unused unused by the demo, ${equivalent:-0} equivalent, $missed missed"
echo "$caught passed, $missed failed"
[ $missed -eq 0 ] && [ $caught -gt 0 ]
