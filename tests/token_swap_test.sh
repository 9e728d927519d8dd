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

# Which tokens the demo passes, per class (token_record_shim.c, built beside the swap shim): a
# swap whose FROM token is not among them is unused and not run. Classes the recorder does not
# list are always run.
recorder="$(dirname "$shim")/libtoken_record_shim.so"
recorded="$work/recorded"
if [ -f "$recorder" ]; then
  GT_RECORD_LOG="$recorded" LD_PRELOAD="$recorder" \
    "$exe" --headless --all-variants --out-dir "$work/record" --references "$work/none" >/dev/null 2>&1
fi
uses() { # uses CLASS TOKEN: the demo passes TOKEN in CLASS, or the recorder cannot tell
  [ -f "$recorded" ] || return 0
  head -1 "$recorded" | tr ' ' '\n' | grep -qx "$1" || return 0
  grep -qix "$1 $(printf '0x%X' "$2")" "$recorded"
}

try() { # try CLASS FROM TO
  uses "$1" "$2" || { unused=$((unused + 1)); return; }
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

# Texture environment, texgen, blending, depth, units, enables (token_classes.h): every token
# the demo passes in these calls, to every other valid token of its class.
try_recorded_classes() {
  local envmodes="0x2100 0x1E01 0x2101 0x0BE2 0x0104" # MODULATE REPLACE DECAL BLEND ADD
  # GL_COMBINE with its initial state is MODULATE of texture and previous (GL 2.1 section
  # 3.8.13): a change to it shows only where the demo set combine state.
  grep -qE '^(CRGB|CALPHA|SOURCE|ORGB|OALPHA) ' "$recorded" 2>/dev/null && envmodes="$envmodes 0x8570"
  local factors="0x0 0x1 0x300 0x301 0x302 0x303 0x304 0x305 0x306 0x307"
  local -A lists=(
    [ENVMODE]="$envmodes"
    [CRGB]="0x1E01 0x2100 0x0104 0x8574 0x8575 0x84E7 0x86AE 0x86AF"
    [CALPHA]="0x1E01 0x2100 0x0104 0x8574 0x8575 0x84E7"
    [SOURCE]="0x1702 0x8576 0x8577 0x8578 0x84C0 0x84C1 0x84C2"
    [ORGB]="0x300 0x301 0x302 0x303" [OALPHA]="0x302 0x303"
    [GENMODE]="0x2401 0x2400 0x2402 0x8511 0x8512" # OBJECT_LINEAR EYE_LINEAR SPHERE NORMAL REFLECTION
    [BLENDS]="$factors 0x308" [BLENDD]="$factors"
    [DEPTH]="0x200 0x201 0x202 0x203 0x204 0x205 0x206 0x207"
    [UNIT]="0x84C0 0x84C1 0x84C2" [MTCOORD]="0x84C0 0x84C1 0x84C2"
    [TARGET]="0xDE0 0xDE1 0x806F 0x8513" # 1D 2D 3D CUBE_MAP
    [COORD]="0xC60 0xC61 0xC62 0xC63")   # GEN_S .. GEN_Q
  [ -f "$recorded" ] || return 0
  local cls from to
  for cls in ENVMODE CRGB CALPHA SOURCE ORGB OALPHA GENMODE BLENDS BLENDD DEPTH UNIT MTCOORD TARGET COORD; do
    for from in $(awk -v c="$cls" '$1 == c { print $2 }' "$recorded"); do
      for to in ${lists[$cls]}; do
        [ $((from)) -eq $((to)) ] && continue
        if listed_equivalent "$cls" "$from" "$to"; then try_equivalent "$cls" "$from" "$to"; else try_recorded "$cls" "$from" "$to"; fi
      done
    done
  done
}
# try for these classes, with one more outcome: a swap whose every render equals the unchanged
# demo's, byte for byte, had no effect on this demo's image (its scene cannot show the
# difference: GL_REPLACE and GL_DECAL on an RGB texture, GL_MODULATE by a white colour), which
# no reference can catch. Demos token_swap_equivalences.txt names "strict" must list each such
# pair with its reason and count an unlisted one as missed; for the others it is reported and
# not counted, so these classes ask nothing of demos written before them.
renders_unchanged() { # renders_unchanged DIR: every render in DIR equals the recorder's
  local f
  for f in "$work/record"/*.png; do
    case $f in *.expected.png | *.diff.png | *.mask.png) continue ;; esac
    cmp -s "$f" "$1/$(basename "$f")" || return 1
  done
}
strict() { awk -v d="$name" '$1 == "strict" { for (i = 2; i <= NF; ++i) if ($i == d) found = 1 } END { exit !found }' "$(dirname "$0")/token_swap_equivalences.txt"; }
no_effect=0
try_recorded() { # try_recorded CLASS FROM TO
  k=$((k + 1))
  GT_SWAP="$1 $2 $3" GT_SWAP_LOG="$work/swaps" LD_PRELOAD="$shim" \
    "$exe" --headless --all-variants --out-dir "$work/$k" --references "$work/none" >"$work/log" 2>&1
  local rc=$? swaps
  swaps=$(cat "$work/swaps" 2>/dev/null || echo 0)
  if [ "$swaps" -eq 0 ]; then
    unused=$((unused + 1))
  elif [ $rc -eq 1 ] && grep -q 'pixels outside the bound' "$work/log"; then
    caught=$((caught + 1))
    echo "caught  $1 $2 -> $3: $(grep -c 'pixels outside the bound' "$work/log") variants fail the reference"
  elif renders_unchanged "$work/$k" && ! strict; then
    no_effect=$((no_effect + 1))
    echo "no effect  $1 $2 -> $3: every render equals the unchanged demo's (not counted)"
  else
    missed=$((missed + 1))
    renders_unchanged "$work/$k" && echo "MISSED  $1 $2 -> $3: no effect on the image; if that holds by construction, list it in token_swap_equivalences.txt"
    echo "MISSED  $1 $2 -> $3 (rc $rc, $swaps calls changed):"; cat "$work/log"
  fi
}
# Swaps token_swap_equivalences.txt lists for this demo as giving the same image by
# construction (each with its reason): run, and every render must equal the recorder's run
# byte for byte; a difference fails as a wrong claim.
listed_equivalent() {
  awk -v d="$name" -v c="$1" -v f="$(printf '0x%X' "$2")" -v t="$(printf '0x%X' "$3")" \
    '$1 == d && $2 == c && toupper($3) == toupper(f) && toupper($4) == toupper(t) { found = 1 }
     END { exit !found }' "$(dirname "$0")/token_swap_equivalences.txt"
}
equivalent=0
try_equivalent() {
  k=$((k + 1))
  GT_SWAP="$1 $2 $3" GT_SWAP_LOG="$work/swaps" LD_PRELOAD="$shim" \
    "$exe" --headless --all-variants --out-dir "$work/$k" --references "$work/none" >"$work/log" 2>&1
  local f differ=0
  for f in "$work/record"/*.png; do
    case $f in *.expected.png | *.diff.png | *.mask.png) continue ;; esac
    cmp -s "$f" "$work/$k/$(basename "$f")" || differ=1
  done
  if [ $differ -eq 0 ]; then
    equivalent=$((equivalent + 1))
    echo "same    $1 $2 -> $3: every render equal, as token_swap_equivalences.txt says"
  else
    missed=$((missed + 1))
    echo "MISSED  $1 $2 -> $3: listed as equivalent, but the renders differ and the check passed"
  fi
}
try_recorded_classes

# Wrap modes on cube maps (the recorder's CUBEWRAP; the swap shim's WRAP class changes them).
# A face's coordinates always lie in [0, 1], where MIRRORED_REPEAT reads what CLAMP_TO_EDGE
# reads: that pair is the same state there and is not tried. llvmpipe (Mesa 22.3.6) ignores
# wrap modes on cube maps and draws every one as CLAMP_TO_EDGE, a defect gl_scene_tests
# (GlScene.CubeMapWrapModesLlvmpipeDrawsAsClampToEdge) keeps catching; these swaps run on
# softpipe, which follows the spec there. softpipe has a cube-map LOD defect of its own
# (GlScene.SoftpipeCubeMapLodIgnoresTheFaceProjection) that makes a mipmapped cube map fail
# unchanged, so a swap counts as caught only if it leaves more pixels outside the bounds than
# the unchanged demo does on softpipe.
try_cube_wraps() {
  [ -f "$recorded" ] || return 0
  grep -q '^CUBEWRAP ' "$recorded" || return 0
  local saved=${GALLIUM_DRIVER-} from to
  export GALLIUM_DRIVER=softpipe
  "$exe" --headless --all-variants --out-dir "$work/cube-baseline" --references "$work/none" >/dev/null 2>&1
  cube_baseline=$(outside_sum "$work/cube-baseline")
  for from in $(awk '$1 == "CUBEWRAP" { print $2 }' "$recorded"); do
    for to in $wraps; do
      [ $((from)) -eq $((to)) ] && continue
      [ $((from)) -eq $((0x812F)) ] && [ $((to)) -eq $((0x8370)) ] && continue
      [ $((from)) -eq $((0x8370)) ] && [ $((to)) -eq $((0x812F)) ] && continue
      try_cube "$from" "$to"
    done
  done
  if [ -n "$saved" ]; then export GALLIUM_DRIVER=$saved; else unset GALLIUM_DRIVER; fi
}
outside_sum() { awk -F, 'FNR > 1 { s += $9 } END { print s + 0 }' "$1/report.csv" 2>/dev/null || echo 0; }
try_cube() { # the WRAP swap, on cube maps, on softpipe
  k=$((k + 1))
  GT_SWAP="WRAP $1 $2" GT_SWAP_LOG="$work/swaps" LD_PRELOAD="$shim" \
    "$exe" --headless --all-variants --out-dir "$work/$k" --references "$work/none" >"$work/log" 2>&1
  local rc=$? swaps outside
  swaps=$(cat "$work/swaps" 2>/dev/null || echo 0)
  outside=$(outside_sum "$work/$k")
  if [ "$swaps" -eq 0 ]; then
    unused=$((unused + 1))
  elif [ $rc -eq 1 ] && [ "$outside" -gt "$cube_baseline" ]; then
    caught=$((caught + 1))
    echo "caught  CUBEWRAP $1 -> $2 (softpipe): $outside pixels outside the bounds, $cube_baseline unchanged"
  else
    missed=$((missed + 1))
    echo "MISSED  CUBEWRAP $1 -> $2 (softpipe, rc $rc, $swaps calls changed, $outside pixels outside, $cube_baseline unchanged):"; cat "$work/log"
  fi
}
try_cube_wraps

[ "${no_effect:-0}" -gt 0 ] && echo "$name: $no_effect token changes had no effect on its image (not a strict demo: not counted)"
[ "${equivalent:-0}" -gt 0 ] && echo "$name: $equivalent token changes give the same image by construction (token_swap_equivalences.txt), checked"
echo "$name: $caught token changes caught, $unused unused by the demo, $missed missed"
echo "$caught passed, $missed failed"
[ $missed -eq 0 ] && [ $caught -gt 0 ]
