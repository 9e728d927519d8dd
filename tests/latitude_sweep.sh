#!/usr/bin/env bash
# How tight the bounds are: patches each latitude constant of the reference x4 and x0.5 (one at
# a time) in a scratch copy of this tree, rebuilds only the tests that render against the
# bounds, runs them on llvmpipe and softpipe, and prints a Markdown table of what failed.
# A constant multiplied by 4 must make a test fail (gl_latitude_tests' perturbation just beyond
# it is then accepted); halved, a render that needs it falls outside, where one can
# (docs/reference.md, "How tight the bounds are", keeps the table and the notes).
#
# usage: tests/latitude_sweep.sh [--scratch DIR] [--out FILE] [--factors "4 2 0.5"] [NAME...]
#   NAME: only these constants (default: all of the table below)
#   --scratch DIR  where the copy and its build live (default: $TMPDIR/gltexlab-latitude-sweep;
#                  kept between runs, so a second run rebuilds little)
#   --out FILE     also write the table there
# Needs what ./gltexlab run needs; takes about a minute per patched build on two cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd -P)
scratch=${TMPDIR:-/tmp}/gltexlab-latitude-sweep
out=""
factors="4 2 0.5"
names=()
while [ $# -gt 0 ]; do
  case $1 in
    --scratch) scratch=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --factors) factors=$2; shift 2 ;;
    -h | --help) sed -n '2,14p' "$0"; exit 0 ;;
    -*) echo "latitude_sweep: unknown option $1" >&2; exit 2 ;;
    *) names+=("$1"); shift ;;
  esac
done

# NAME | file | Perl regex whose group 1 is the constant's value (the line is rewritten as
# (value) * FACTOR) | what it is
constants=(
  "kSubTexel|common/ref/precision.hpp|constexpr double kSubTexel = ([^;]+);|sub-texel coordinate"
  "kFramebufferRounding|common/ref/precision.hpp|constexpr double kFramebufferRounding = ([^;]+);|framebuffer rounding"
  "float_color_latitude|common/ref/precision.hpp|return (std::ldexp\\(1\\.0, e - 25\\));|float colour"
  "kLinearArithmetic|common/ref/precision.hpp|constexpr double kLinearArithmetic = ([^;]+);|LINEAR arithmetic"
  "kPlaneEvaluation|common/ref/precision.hpp|constexpr double kPlaneEvaluation = ([^;]+);|plane evaluation"
  "kDivision|common/ref/precision.hpp|constexpr double kDivision = ([^;]+);|division by q"
  "kLodPrecision|common/ref/precision.hpp|constexpr double kLodPrecision = ([^;]+);|log2 and bias"
  "kMipWeightPrecision|common/ref/precision.hpp|constexpr double kMipWeightPrecision = ([^;]+);|mip weight"
  "kMipLerpArithmetic|common/ref/precision.hpp|constexpr double kMipLerpArithmetic = ([^;]+);|mip lerp arithmetic"
  "kSnapPerAxis|common/ref/raster.hpp|constexpr double kSnapPerAxis = ([^;]+);|vertex snapping, coverage"
  "kFloatInterpolationUlps|common/ref/raster.hpp|constexpr double kFloatInterpolationUlps = ([^;]+);|scene float interpolation"
  "kTexEnvProductRounding|common/ref/texenv.hpp|constexpr double kTexEnvProductRounding = ([^;]+);|texenv product"
  "kTexEnvFloatArithmetic|common/ref/texenv.hpp|constexpr double kTexEnvFloatArithmetic = ([^;]+);|texenv float"
  "kEwaCutoffScale|common/ref/anisotropic.cpp|const double kEwaCutoffScale = ([^;]+);|anisotropic footprint scale"
  "kReconstructionRadius|common/ref/anisotropic.hpp|constexpr double kReconstructionRadius = ([^;]+);|anisotropic radius"
)

gl_suites="latitude differential anisotropic float_color texenv raster scene mipmap"
targets=()
for s in $gl_suites; do targets+=("gl_${s}_tests"); done
targets+=(wrap_modes magnification)
latitude_re='^snapshot\.gl_latitude\.'
others_re='^snapshot\.(gl_(differential|anisotropic|float_color|texenv|raster|scene|mipmap)\.|(wrap_modes|magnification)\.(egl|osmesa)\.)'

mkdir -p "$scratch/src"
echo "latitude_sweep: copying the tree to $scratch/src" >&2
# Only files that differ are copied, with a fresh time, so the scratch build rebuilds exactly
# what changed (tar would keep the tree's older times, and a stale patched object would stay).
rm -rf "$scratch/new" && mkdir -p "$scratch/new"
(cd "$root" && git ls-files -z -co --exclude-standard | tar --null -T - -cf -) |
  tar -xf - -C "$scratch/new"
(cd "$scratch/new" && find . -type f -print0) | while IFS= read -r -d '' f; do
  if ! cmp -s "$scratch/new/$f" "$scratch/src/$f"; then
    mkdir -p "$(dirname "$scratch/src/$f")" && cp "$scratch/new/$f" "$scratch/src/$f"
  fi
done
if [ ! -f "$scratch/build/build.ninja" ]; then
  cmake -S "$scratch/src" -B "$scratch/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    >"$scratch/configure.log" 2>&1 || { cat "$scratch/configure.log" >&2; exit 1; }
fi

build_and_test() { # prints "latitude_failures|other_failures" (test names, or "-")
  if ! cmake --build "$scratch/build" -j 2 --target "${targets[@]}" >"$scratch/build.log" 2>&1; then
    echo "BUILD FAILED|BUILD FAILED"
    return
  fi
  local lat oth
  lat=$(cd "$scratch/build" && ctest -R "$latitude_re" --output-on-failure 2>&1 |
    sed -n 's/^[[:space:]]*[0-9]* - \(.*\) (Failed).*/\1/p' | sed 's/^snapshot\.//' | paste -sd' ' -)
  oth=$(cd "$scratch/build" && ctest -R "$others_re" -j 2 2>&1 |
    sed -n 's/^[[:space:]]*[0-9]* - \(.*\) (Failed).*/\1/p' | sed 's/^snapshot\.//' | paste -sd' ' -)
  echo "${lat:--}|${oth:--}"
}

# Which gl_latitude tests failed, per driver: the names of the failed gtest cases.
latitude_cases() {
  local d cases=""
  for d in llvmpipe softpipe; do
    local f
    f=$(cd "$scratch/build" && GALLIUM_DRIVER=$d ./tests/gl_latitude_tests 2>&1 |
      sed -n 's/^\[  FAILED  \] \([A-Za-z0-9_]*\.[A-Za-z0-9_]*\) (.*/\1/p' | sed 's/^[A-Za-z]*\.//' |
      paste -sd',' -)
    [ -n "$f" ] && cases+="$d: $f; "
  done
  echo "${cases%; }"
}

table="| constant | what | x${factors// / | x} |"$'\n'"|---|---|$(for _ in $factors; do printf -- '---|'; done)"$'\n'
if [ -n "$out" ]; then printf '%s' "$table" >"$out"; fi # rows follow as they finish
echo "latitude_sweep: baseline build" >&2
baseline=$(build_and_test)
[ "$baseline" = "-|-" ] || echo "latitude_sweep: the unpatched tree fails: $baseline" >&2
for entry in "${constants[@]}"; do
  IFS='|' read -r name file regex what <<<"$entry"
  if [ ${#names[@]} -gt 0 ] && [[ ! " ${names[*]} " == *" $name "* ]]; then continue; fi
  row="| \`$name\` | $what |"
  for f in $factors; do
    cp "$root/$file" "$scratch/src/$file"
    if ! F=$f RE=$regex perl -0pi -e 'my $n = s/$ENV{RE}/my $m = $&; my $v = $1; $m =~ s|\Q$v\E|($v) * $ENV{F}|; $m/e; die "no match\n" unless $n' "$scratch/src/$file"; then
      row+=" patch failed |"
      continue
    fi
    echo "latitude_sweep: $name x$f" >&2
    result=$(build_and_test)
    IFS='|' read -r lat oth <<<"$result"
    if [ "$lat" = "BUILD FAILED" ]; then
      cell="build failed"
    else
      cell=""
      if [ "$lat" != "-" ]; then
        cell="$(latitude_cases)"
        [ -n "$cell" ] || cell="$lat"
      fi
      [ "$oth" != "-" ] && cell="${cell:+$cell; }also $oth"
      [ -n "$cell" ] || cell="all pass"
    fi
    row+=" $cell |"
    cp "$root/$file" "$scratch/src/$file"
  done
  table+="$row"$'\n'
  if [ -n "$out" ]; then printf '%s\n' "$row" >>"$out"; fi
done
# Leave the scratch build unpatched for the next run.
build_and_test >/dev/null
printf '%s' "$table"
