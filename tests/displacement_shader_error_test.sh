#!/usr/bin/env bash
# A broken displacement program stops the demo with the driver's log pointing at the file and
# line, as shader_error_test.sh checks for bump_mapping's fragment shader: here the vertex
# shader, whose texture fetch is what the demo is about. A syntax error on the texture2DLod
# line, a texture2D with a bias (not allowed in a vertex shader, GLSL 1.20 section 8.7), a
# varying the vertex shader never writes (a link error) and a missing file each exit non-zero
# with one clear message (gt_shader.h).
# usage: displacement_shader_error_test.sh DEMO_EXE SHADER_DIR WORKDIR
set -uo pipefail
exe=$1 shaders=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

run() { # run DIR: the demo's headless frame with shaders from DIR; sets rc and log
  GT_SHADER_DIR="$1" "$exe" --headless --out "$work/frame.png" >"$work/log" 2>&1
  rc=$?
}
copy() { mkdir -p "$work/$1" && cp "$shaders"/displacement.* "$work/$1/"; }

run "$shaders"
[ $rc -eq 0 ] || { cat "$work/log"; fail "the shipped shaders do not run (rc $rc)"; }

# Compile error in the vertex shader: the height fetch gets a stray operator.
copy syntax
line=$(grep -n 'texture2DLod(' "$work/syntax/displacement.vert" | head -1 | cut -d: -f1)
[ -n "$line" ] || fail "displacement.vert has no texture2DLod( line to break"
sed -i "${line}s/;\$/ * ;/" "$work/syntax/displacement.vert"
run "$work/syntax"
[ $rc -ne 0 ] || fail "a syntax error on line $line did not stop the demo"
grep -q "$work/syntax/displacement.vert:$line:[0-9]*: .*error" "$work/log" ||
  { cat "$work/log"; fail "the compile log does not name displacement.vert:$line"; }
grep -q "does not compile" "$work/log" || fail "no 'does not compile' line"
echo "compile error: $(grep -m1 "displacement.vert:$line:" "$work/log")"

# The fetch with a bias: a fragment-shader form, refused in a vertex shader.
copy bias
sed -i "${line}s/texture2DLod(height_map, gl_MultiTexCoord0.st, 0.0)/texture2D(height_map, gl_MultiTexCoord0.st, 0.0)/" "$work/bias/displacement.vert"
grep -q 'texture2D(height_map, gl_MultiTexCoord0.st, 0.0)' "$work/bias/displacement.vert" ||
  fail "could not write the biased fetch"
run "$work/bias"
[ $rc -ne 0 ] || fail "texture2D with a bias in the vertex shader did not stop the demo"
grep -q "$work/bias/displacement.vert:$line:[0-9]*: .*error" "$work/log" ||
  { cat "$work/log"; fail "the compile log does not name displacement.vert:$line for the bias"; }
echo "biased fetch: $(grep -m1 "displacement.vert:$line:" "$work/log")"

# Link error: the fragment shader reads a varying the vertex shader never writes.
copy link
sed -i 's/^void main() {$/varying vec4 never_written;\nvoid main() {/' "$work/link/displacement.frag"
sed -i 's/gl_FragColor = gl_Color;/gl_FragColor = gl_Color + never_written;/' "$work/link/displacement.frag"
grep -q 'gl_Color + never_written' "$work/link/displacement.frag" || fail "could not break the link"
run "$work/link"
[ $rc -ne 0 ] || fail "a link error did not stop the demo"
grep -q "do not link" "$work/log" || { cat "$work/log"; fail "no 'do not link' line"; }
grep -q "never_written" "$work/log" || { cat "$work/log"; fail "the link log does not name the varying"; }
echo "link error: $(grep -m1 never_written "$work/log")"

# A missing file.
mkdir -p "$work/missing" && cp "$shaders"/displacement.frag "$work/missing/"
run "$work/missing"
if [ $rc -eq 0 ] || ! grep -q "cannot read $work/missing/displacement.vert" "$work/log"; then
  cat "$work/log"; fail "a missing shader was not reported by name"
fi
echo "missing file: $(head -1 "$work/log")"
echo "shader errors: compile, vertex-stage, link and missing-file errors each stop the demo naming the file"
