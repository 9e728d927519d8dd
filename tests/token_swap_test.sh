#!/usr/bin/env bash
# Changing any token a demo passes to GL, and not its reference, must make the demo's snapshot
# test fail. A first run with the shim in LOG mode records every token the demo passes, per
# class and variant (see token_swap_shim.c), and renders the unchanged variants. Then every
# token used is changed to every other token of its class, in the GL calls only: first in the
# first variant that passes it, alone; if that one still passes, in all variants at once. Some
# variant that passed unchanged must then fail verification ("caught"). Only tokens the demo
# uses are tried. A change that alters no pixel of any variant is reported as "no effect" (no
# verifier can see it: GL_DECAL and GL_REPLACE on an RGB texture, a min filter in a magnified
# scene, a hint Mesa ignores); one that alters pixels the verifier accepts, or raises a GL
# error, is "MISSED" and fails the test. Swaps never make GL read past the client's image:
# formats only lose components, types keep their size. Swapped runs verify with
# GT_VERIFY_STOP_AT_FIRST=1: a caught change needs one pixel outside, not all of them bounded
# (the softpipe cube-wrap swaps compare counts and verify every pixel).
# usage: token_swap_test.sh SHIM.so DEMO_EXE WORKDIR
set -uo pipefail
shim=$1 exe=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
name=$(basename "$exe")

# Which tokens the demo passes, per class (token_record_shim.c, built beside the swap shim): a
# swap whose FROM token is not among them is unused and not run. Classes the recorder does not
# list are always run.
recorder="$(dirname "$shim")/libtoken_record_shim.so"
recorded="$work/recorded"
if [ -f "$recorder" ]; then
  GT_RECORD_LOG="$recorded" LD_PRELOAD="$recorder${LD_PRELOAD:+:$LD_PRELOAD}" \
    "$exe" --headless --all-variants --out-dir "$work/record" --references "$work/none" >/dev/null 2>&1
fi
uses() { # uses CLASS TOKEN: the demo passes TOKEN in CLASS, or the recorder cannot tell
  [ -f "$recorded" ] || return 0
  head -1 "$recorded" | tr ' ' '\n' | grep -qx "$1" || return 0
  grep -qix "$1 $(printf '0x%X' "$2")" "$recorded"
}

unused=0 # recorder classes count tokens the demo never passes here

# The tokens of each class (hex, as the shim logs them).
declare -A class_tokens=(
  [WRAP]="0x2901 0x8370 0x812F 0x812D 0x2900" # REPEAT MIRRORED_REPEAT CLAMP_TO_EDGE _BORDER CLAMP
  [MAG]="0x2600 0x2601"                       # NEAREST LINEAR
  [MIN]="0x2600 0x2601 0x2700 0x2701 0x2702 0x2703" # ... NEAREST_MIPMAP_NEAREST .. LINEAR_MIPMAP_LINEAR
  [ENV]="0x2100 0x1E01 0x2101 0x0BE2 0x0104"  # MODULATE REPLACE DECAL BLEND ADD
  [HINT]="0x1100 0x1101 0x1102"               # DONT_CARE FASTEST NICEST
  [ENABLE]="0x0DE0 0x0DE1 0x806F 0x8513"      # TEXTURE_1D _2D _3D _CUBE_MAP
  [PRIM]="0x0004 0x0005 0x0006 0x0007 0x0009" # TRIANGLES _STRIP _FAN QUADS POLYGON
  [MATRIX]="0x1700 0x1701 0x1702"             # MODELVIEW PROJECTION TEXTURE
)
# Internal formats, one per group of equivalent ones (1, GL_LUMINANCE and GL_LUMINANCE8 ...).
ifmt_to="0x1909 0x190A 0x1907 0x1908 0x1906 0x8049" # LUMINANCE _ALPHA RGB RGBA ALPHA INTENSITY
ifmt_group() {
  case $1 in
    0x0001 | 0x1909 | 0x8040) echo L ;; 0x0002 | 0x190A | 0x8045) echo LA ;;
    0x0003 | 0x1907 | 0x8051) echo RGB ;; 0x0004 | 0x1908 | 0x8058) echo RGBA ;;
    0x1906 | 0x803C) echo A ;; 0x8049 | 0x804B) echo I ;; *) echo "$1" ;;
  esac
}
format_to="0x1909 0x190A 0x1907 0x80E0 0x1908 0x80E1" # LUMINANCE _ALPHA RGB BGR RGBA BGRA
components() {
  case $1 in
    0x1903 | 0x1904 | 0x1905 | 0x1906 | 0x1909) echo 1 ;; 0x190A) echo 2 ;;
    0x1907 | 0x80E0) echo 3 ;; 0x1908 | 0x80E1) echo 4 ;; *) echo 0 ;;
  esac
}

# The tokens FROM may become in class CLASS.
targets() { # targets CLASS FROM
  local cls=$1 from=$2 to
  case $cls in
    GLU_IFMT | TEX_IFMT)
      for to in $ifmt_to; do [ "$(ifmt_group "$to")" = "$(ifmt_group "$from")" ] || echo "$to"; done ;;
    GLU_FORMAT | TEX_FORMAT)
      for to in $format_to; do
        [ "$to" != "$from" ] && [ "$(components "$to")" -le "$(components "$from")" ] && echo "$to"
      done
      # A one-component image (a height map in GL_LUMINANCE) has no smaller format: it becomes
      # another one-component one, GL_RED or GL_ALPHA (the same bytes, another channel).
      if [ "$(components "$from")" -eq 1 ]; then
        for to in 0x1903 0x1906; do [ "$to" != "$from" ] && echo "$to"; done
      fi ;;
    GLU_TYPE | TEX_TYPE) # UNSIGNED_BYTE <-> BYTE: the same size, other values
      case $from in 0x1401) echo 0x1400 ;; 0x1400) echo 0x1401 ;; esac ;;
    PRIM) # a quad as a fan is the same quad split along v0-v2: conforming, not a change
      for to in 0x0004 0x0005 0x0006; do
        [ "$to" = "$from" ] && continue
        [ "$to" = 0x0006 ] && { [ "$from" = 0x0007 ] || [ "$from" = 0x0009 ]; } && continue
        echo "$to"
      done ;;
    *) for to in ${class_tokens[$cls]:-}; do [ "$to" = "$from" ] || echo "$to"; done ;;
  esac
}

# The unchanged run: every variant, with the shim recording tokens per frame (= variant).
GT_SWAP=LOG GT_SWAP_LOG="$work/used" LD_PRELOAD="$shim${LD_PRELOAD:+:$LD_PRELOAD}" "$exe" --headless --all-variants \
  --out-dir "$work/base" --references "$work/none" >"$work/base.log" 2>&1
# Variant k (a frame): its --set arguments, its file stem, and whether it passes unchanged
# (outside = 0, no GL error). Only those can show a change; the others must be Mesa defects
# listed in expected_failures.txt for this driver.
mapfile -t variant_sets < <(awk -F, 'FNR > 1 { v = $2; gsub(/ /, " --set ", v); print (v == "default" ? "" : "--set " v) }' "$work/base/report.csv")
mapfile -t variant_stems < <(awk -F, 'FNR > 1 { print $14 }' "$work/base/report.csv")
mapfile -t variant_ok < <(awk -F, 'FNR > 1 { print ($9 == 0 && $0 !~ /GL error/) }' "$work/base/report.csv")
defects=$(awk -v d="$name" -v r="${GALLIUM_DRIVER:-llvmpipe}" '$1 == d && $2 == r { print $3 }' \
  "$(dirname "$0")/expected_failures.txt")
ok_frames=()
for f in "${!variant_stems[@]}"; do
  if [ "${variant_ok[$f]}" = 1 ]; then ok_frames+=("$f"); continue; fi
  echo "$defects" | grep -qx "${variant_stems[$f]}" && continue
  echo "$name: variant ${variant_stems[$f]} fails unchanged:"; cat "$work/base.log"; exit 1
done
if [ ${#ok_frames[@]} -eq 0 ] || [ ! -s "$work/used" ]; then
  echo "$name: no variant passes unchanged, or the demo passes no token:"; cat "$work/base.log"
  exit 1
fi

# Variants that pass unchanged and fail now (pixels outside): the change is caught there.
newly_failing() { # newly_failing REPORT_CSV
  local f n=0
  for f in "${ok_frames[@]}"; do
    awk -F, -v s="${variant_stems[$f]}" 'FNR > 1 && $14 == s && $9 > 0 { found = 1 } END { exit !found }' "$1" && n=$((n + 1))
  done
  echo $n
}

# A change is tried first in the first variant that passes FROM, alone; if that variant does
# not fail, in every variant in one --all-variants run, which must then fail, or render every
# variant as before ("no effect").
caught=0 missed=0 no_effect=0 uncovered=0 k=0
try() { # try CLASS FROM TO FRAME
  local cls=$1 from=$2 to=$3 frame=$4 d f
  k=$((k + 1)) d=$work/$k
  # shellcheck disable=SC2086 # the --set words split on purpose
  GT_VERIFY_STOP_AT_FIRST=1 GT_SWAP="$cls $from $to" GT_SWAP_LOG="$d.swaps" LD_PRELOAD="$shim${LD_PRELOAD:+:$LD_PRELOAD}" "$exe" --headless --verify \
    ${variant_sets[$frame]} --out "$d.png" --references "$work/none" </dev/null >"$d.log" 2>&1
  rm -f "$d.png"
  if grep -q 'pixels outside the bound' "$d.log"; then
    caught=$((caught + 1))
    echo "caught     $cls $from -> $to: $(grep -o '[0-9]* pixels outside the bound' "$d.log") (${variant_sets[$frame]:-default})"
    return
  fi
  GT_VERIFY_STOP_AT_FIRST=1 GT_SWAP="$cls $from $to" GT_SWAP_LOG="$d.swaps" LD_PRELOAD="$shim${LD_PRELOAD:+:$LD_PRELOAD}" "$exe" --headless \
    --all-variants --out-dir "$d" --references "$work/none" </dev/null >"$d.log" 2>&1
  local same=1 n; n=$(newly_failing "$d/report.csv")
  for f in "${variant_stems[@]}"; do cmp -s "$d/$f.png" "$work/base/$f.png" || same=0; done
  rm -rf "$d"
  if [ "$n" -gt 0 ]; then
    caught=$((caught + 1))
    echo "caught     $cls $from -> $to: $n variants fail the reference"
  elif [ $same -eq 1 ] && ! grep -q 'GL error' "$d.log" && [ "$(cat "$d.swaps")" -gt 0 ]; then
    no_effect=$((no_effect + 1))
    echo "no effect  $cls $from -> $to: $(cat "$d.swaps") calls changed, every variant renders as before"
  else
    missed=$((missed + 1))
    echo "MISSED     $cls $from -> $to (some render differs, or a GL error; none fails the reference):"
    cat "$d.log"
  fi
}

# Swaps token_swap_equivalences.txt lists for this demo as the same state by construction (each
# with its reason). In the classes above, two such tokens may still reach the driver's
# arithmetic by different paths (llvmpipe's GL_MIRRORED_REPEAT weights differ from its
# GL_CLAMP_TO_EDGE ones by one unit where every coordinate lies in [0, 1], where GL 2.1 section
# 3.8.7 makes the two the same function): the swap runs on every variant, and every variant
# that passes unchanged must still pass its reference; one that fails shows the claim wrong.
# The recorded classes below require byte-identical renders instead (try_equivalent).
listed_equivalent() {
  awk -v d="$name" -v c="$1" -v f="$(printf '0x%X' "$2")" -v t="$(printf '0x%X' "$3")" \
    '$1 == d && $2 == c && toupper($3) == toupper(f) && toupper($4) == toupper(t) { found = 1 }
     END { exit !found }' "$(dirname "$0")/token_swap_equivalences.txt"
}
equivalent=0
try_listed() { # try_listed CLASS FROM TO
  local d
  k=$((k + 1)) d=$work/$k
  GT_VERIFY_STOP_AT_FIRST=1 GT_SWAP="$1 $2 $3" GT_SWAP_LOG="$d.swaps" LD_PRELOAD="$shim${LD_PRELOAD:+:$LD_PRELOAD}" "$exe" --headless \
    --all-variants --out-dir "$d" --references "$work/none" </dev/null >"$d.log" 2>&1
  local n; n=$(newly_failing "$d/report.csv")
  if [ "$n" -eq 0 ] && ! grep -q 'GL error' "$d.log" && [ "$(cat "$d.swaps")" -gt 0 ]; then
    equivalent=$((equivalent + 1))
    echo "same       $1 $2 -> $3: every variant still passes, as token_swap_equivalences.txt says"
  else
    missed=$((missed + 1))
    echo "MISSED     $1 $2 -> $3: listed as the same state, but $n variants fail (or a GL error):"
    cat "$d.log"
  fi
  rm -rf "$d"
}

# The recorded classes (below) are logged per frame too, for try_recorded's first try; the
# loop here leaves them to it.
recorded_classes="ENVMODE CRGB CALPHA SOURCE ORGB OALPHA GENMODE BLENDS BLENDD DEPTH UNIT MTCOORD TARGET COORD AFUNC DMASK PXTYPE ZOOM CAP PSPRITE"
while read -r cls from; do
  # The first variant that passes FROM and passes unchanged; frame 0 may be init(), whose
  # state every variant inherits, so without one any variant that passes unchanged will do.
  frame=${ok_frames[0]}
  while read -r f; do
    [ "${variant_ok[$f]:-0}" = 1 ] && { frame=$f; break; }
  done < <(awk -v c="$cls" -v t="$from" '$1 == c && $2 == t { print $3 }' "$work/used")
  tos=$(targets "$cls" "$from")
  if [ -z "$tos" ]; then
    uncovered=$((uncovered + 1)); echo "UNCOVERED  $cls $from: no token to change it to"; continue
  fi
  for to in $tos; do
    if listed_equivalent "$cls" "$from" "$to"; then try_listed "$cls" "$from" "$to"; else try "$cls" "$from" "$to" "$frame"; fi
  done
done < <(awk -v r="$recorded_classes" 'BEGIN { n = split(r, a, " "); for (i = 1; i <= n; ++i) skip[a[i]] = 1 }
  !skip[$1] && !seen[$1 " " $2]++ { print $1, $2 }' "$work/used")

# Texture environment, texgen, blending, alpha and depth tests, depth mask, units, enables,
# glDrawPixels' type, pixel zoom and point sprites (token_classes.h): every token the demo
# passes in these calls, to every other valid token of its class.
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
    [COORD]="0xC60 0xC61 0xC62 0xC63"    # GEN_S .. GEN_Q
    [AFUNC]="0x200 0x201 0x202 0x203 0x204 0x205 0x206 0x207" # NEVER .. ALWAYS
    [DMASK]="0x0 0x1" [PSPRITE]="0x0 0x1" # GL_FALSE, GL_TRUE
    [PXTYPE]="0x1400 0x1401"             # BYTE, UNSIGNED_BYTE: the same size, never a longer read
    [ZOOM]="0x1 0x2 0x3 0x4 0x8 0x10"    # whole factors 1 .. 16
    [CAP]="0x0")                         # glEnable <-> glDisable of the cap (TO is not read)
  [ -f "$recorded" ] || return 0
  local cls from to
  for from in $(awk '$1 == "ZOOMFRAC" { print $2 }' "$recorded"); do
    uncovered=$((uncovered + 1)); echo "UNCOVERED  ZOOM: a glPixelZoom factor that is no whole number >= 1 (the shim swaps only those)"
  done
  for cls in $recorded_classes; do
    for from in $(awk -v c="$cls" '$1 == c { print $2 }' "$recorded"); do
      local tos=${lists[$cls]}
      # A zoom factor Z becomes Z - 1 and Z + 1: the smallest change a whole factor can make,
      # one pixel per pixel group (any larger one moves the same edges further).
      [ "$cls" = ZOOM ] && tos="$(printf '0x%X 0x%X' $((from - 1)) $((from + 1)))" && [ $((from)) -eq 1 ] && tos=0x2
      for to in $tos; do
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
try_recorded() { # try_recorded CLASS FROM TO
  k=$((k + 1))
  # First in the first variant (passing unchanged) whose frame passes FROM, alone, as try does:
  # a swap caught there needs no run of every variant.
  local f frame=""
  while read -r f; do
    [ "${variant_ok[$f]:-0}" = 1 ] && { frame=$f; break; }
  done < <(awk -v c="$1" -v t="$(printf '0x%04X' "$2")" '$1 == c && toupper($2) == toupper(t) { print $3 }' "$work/used")
  if [ -n "$frame" ]; then
    # shellcheck disable=SC2086 # the --set words split on purpose
    GT_VERIFY_STOP_AT_FIRST=1 GT_SWAP="$1 $2 $3" GT_SWAP_LOG="$work/swaps" LD_PRELOAD="$shim${LD_PRELOAD:+:$LD_PRELOAD}" "$exe" --headless --verify \
      ${variant_sets[$frame]} --out "$work/$k.png" --references "$work/none" </dev/null >"$work/log" 2>&1
    rm -f "$work/$k.png"
    if grep -q 'pixels outside the bound' "$work/log"; then
      caught=$((caught + 1))
      echo "caught  $1 $2 -> $3: $(grep -o '[0-9]* pixels outside the bound' "$work/log" | head -1) (${variant_sets[$frame]:-default})"
      return
    fi
  fi
  GT_VERIFY_STOP_AT_FIRST=1 GT_SWAP="$1 $2 $3" GT_SWAP_LOG="$work/swaps" LD_PRELOAD="$shim${LD_PRELOAD:+:$LD_PRELOAD}" \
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
# byte for byte; a difference fails as a wrong claim. A line whose reason starts with
# "conforming:" claims less: the two states differ only where the spec lets a conforming GL
# draw either (a comparison against a reference value that is a rounding tie), so the renders
# may differ, but every variant must still pass the reference, and some render must differ
# (else the line should claim the same image).
listed_conforming() {
  awk -v d="$name" -v c="$1" -v f="$(printf '0x%X' "$2")" -v t="$(printf '0x%X' "$3")" \
    '$1 == d && $2 == c && toupper($3) == toupper(f) && toupper($4) == toupper(t) && $5 == "conforming:" { found = 1 }
     END { exit !found }' "$(dirname "$0")/token_swap_equivalences.txt"
}
conforming=0 # (equivalent counts the logged classes' listed swaps too)
try_equivalent() {
  k=$((k + 1))
  GT_VERIFY_STOP_AT_FIRST=1 GT_SWAP="$1 $2 $3" GT_SWAP_LOG="$work/swaps" LD_PRELOAD="$shim${LD_PRELOAD:+:$LD_PRELOAD}" \
    "$exe" --headless --all-variants --out-dir "$work/$k" --references "$work/none" >"$work/log" 2>&1
  local f differ=0
  for f in "$work/record"/*.png; do
    case $f in *.expected.png | *.diff.png | *.mask.png) continue ;; esac
    cmp -s "$f" "$work/$k/$(basename "$f")" || differ=1
  done
  if listed_conforming "$1" "$2" "$3"; then
    if [ $differ -eq 1 ] && ! grep -q 'pixels outside the bound\|GL error' "$work/log" &&
      [ "$(awk -F, 'FNR > 1 && $9 > 0' "$work/$k/report.csv" | wc -l)" -eq 0 ]; then
      conforming=$((conforming + 1))
      echo "conforming  $1 $2 -> $3: renders differ only where either is conforming, as token_swap_equivalences.txt says"
    else
      missed=$((missed + 1))
      echo "MISSED  $1 $2 -> $3: listed as conforming, but $([ $differ -eq 0 ] && echo 'every render is equal (list it as the same image)' || echo 'a variant fails')"
    fi
  elif [ $differ -eq 0 ]; then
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
wraps=${class_tokens[WRAP]}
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
  GT_SWAP="WRAP $1 $2" GT_SWAP_LOG="$work/swaps" LD_PRELOAD="$shim${LD_PRELOAD:+:$LD_PRELOAD}" \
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
[ "${conforming:-0}" -gt 0 ] && echo "$name: $conforming token changes differ only within what the spec allows (token_swap_equivalences.txt), checked"
echo "$name: $caught token changes caught, $no_effect without effect, $missed missed, $uncovered tokens uncovered"
echo "$caught passed, $missed failed"
[ $missed -eq 0 ] && [ $uncovered -eq 0 ] && [ $caught -gt 0 ]
