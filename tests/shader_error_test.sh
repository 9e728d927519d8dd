#!/usr/bin/env bash
# A broken GLSL program stops a demo with the driver's log pointing at the file and line:
# a syntax error in the fragment shader on a known line (its gl_FragColor line), a varying the
# vertex shader never writes (a link error), and a missing file each exit non-zero with one
# clear message (gt_shader.h).
# usage: shader_error_test.sh DEMO_EXE SHADER_DIR WORKDIR [VERT FRAG]   (default bump.vert bump.frag)
set -uo pipefail
exe=$1 shaders=$2 work=$3 vert=${4:-bump.vert} frag=${5:-bump.frag}
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

run() { # run DIR: the demo's headless frame with shaders from DIR; sets rc and log
  GT_SHADER_DIR="$1" "$exe" --headless --size 32x32 --out "$work/frame.png" >"$work/log" 2>&1
  rc=$?
}
copy() { mkdir -p "$1" && cp "$shaders/$vert" "$shaders/$frag" "$1/"; }

# The unchanged shaders work.
run "$shaders"
[ $rc -eq 0 ] || { cat "$work/log"; fail "the shipped shaders do not run (rc $rc)"; }

# Compile error: the line that writes gl_FragColor gets a stray operator.
copy "$work/syntax"
line=$(grep -n 'gl_FragColor = .*;' "$work/syntax/$frag" | head -1 | cut -d: -f1)
[ -n "$line" ] || fail "$frag has no one-line 'gl_FragColor = ...;' to break"
sed -i "${line}s/;\$/ + ;/" "$work/syntax/$frag"
run "$work/syntax"
[ $rc -ne 0 ] || fail "a syntax error on line $line did not stop the demo"
grep -q "$work/syntax/$frag:$line:[0-9]*: .*error" "$work/log" ||
  { cat "$work/log"; fail "the compile log does not name $frag:$line"; }
grep -q "does not compile" "$work/log" || fail "no 'does not compile' line"
echo "compile error: $(grep -m1 "$frag:$line:" "$work/log")"

# Link error: the fragment shader reads a varying the vertex shader never writes.
copy "$work/link"
sed -i "s/^void main() {/varying vec3 never_written;\nvoid main() {/" "$work/link/$frag"
sed -i 's/gl_FragColor = \(.*\);/gl_FragColor = (\1) + vec4(never_written, 0.0);/' "$work/link/$frag"
[ "$(grep -c never_written "$work/link/$frag")" -eq 2 ] || fail "could not break the link"
run "$work/link"
[ $rc -ne 0 ] || fail "a link error did not stop the demo"
grep -q "do not link" "$work/log" || { cat "$work/log"; fail "no 'do not link' line"; }
grep -q "never_written" "$work/log" || { cat "$work/log"; fail "the link log does not name the varying"; }
echo "link error: $(grep -m1 never_written "$work/log")"

# A missing file.
mkdir -p "$work/missing" && cp "$shaders/$vert" "$work/missing/"
run "$work/missing"
if [ $rc -eq 0 ] || ! grep -q "cannot read $work/missing/$frag" "$work/log"; then
  cat "$work/log"
  fail "a missing shader was not reported by name"
fi
echo "missing file: $(head -1 "$work/log")"
echo "shader errors: compile, link and missing-file errors each stop the demo naming the file"
