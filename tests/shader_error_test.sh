#!/usr/bin/env bash
# A broken GLSL program stops a demo with the driver's log pointing at the file and line:
# a syntax error in bump.frag on a known line, a varying the vertex shader never writes (a link
# error), and a missing file each exit non-zero with one clear message (gt_shader.h).
# usage: shader_error_test.sh DEMO_EXE SHADER_DIR WORKDIR
set -uo pipefail
exe=$1 shaders=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

run() { # run DIR: the demo's headless frame with shaders from DIR; sets rc and log
  GT_SHADER_DIR="$1" "$exe" --headless --out "$work/frame.png" >"$work/log" 2>&1
  rc=$?
}

# The unchanged shaders work.
run "$shaders"
[ $rc -eq 0 ] || { cat "$work/log"; fail "the shipped shaders do not run (rc $rc)"; }

# Compile error: the line that normalizes l gets a stray operator.
mkdir -p "$work/syntax" && cp "$shaders"/bump.* "$work/syntax/"
line=$(grep -n 'normalize(' "$work/syntax/bump.frag" | head -1 | cut -d: -f1)
[ -n "$line" ] || fail "bump.frag has no normalize( line to break"
sed -i "${line}s/;\$/ + ;/" "$work/syntax/bump.frag"
run "$work/syntax"
[ $rc -ne 0 ] || fail "a syntax error on line $line did not stop the demo"
grep -q "$work/syntax/bump.frag:$line:[0-9]*: .*error" "$work/log" ||
  { cat "$work/log"; fail "the compile log does not name bump.frag:$line"; }
grep -q "does not compile" "$work/log" || fail "no 'does not compile' line"
echo "compile error: $(grep -m1 "bump.frag:$line:" "$work/log")"

# Link error: the fragment shader reads a varying the vertex shader never writes.
mkdir -p "$work/link" && cp "$shaders"/bump.* "$work/link/"
sed -i 's/^uniform sampler2D base;/uniform sampler2D base;\nvarying vec3 never_written;/' "$work/link/bump.frag"
sed -i 's/gl_FragColor = vec4(max(dot(n, l), 0.0) \* c.rgb, c.a);/gl_FragColor = vec4(max(dot(n, l), 0.0) * c.rgb + never_written, c.a);/' "$work/link/bump.frag"
grep -q never_written "$work/link/bump.frag" || fail "could not break the link"
run "$work/link"
[ $rc -ne 0 ] || fail "a link error did not stop the demo"
grep -q "do not link" "$work/log" || { cat "$work/log"; fail "no 'do not link' line"; }
grep -q "never_written" "$work/log" || { cat "$work/log"; fail "the link log does not name the varying"; }
echo "link error: $(grep -m1 never_written "$work/log")"

# A missing file.
mkdir -p "$work/missing" && cp "$shaders"/bump.vert "$work/missing/"
run "$work/missing"
[ $rc -ne 0 ] && grep -q "cannot read $work/missing/bump.frag" "$work/log" ||
  { cat "$work/log"; fail "a missing shader was not reported by name"; }
echo "missing file: $(cat "$work/log" | head -1)"
echo "shader errors: compile, link and missing-file errors each stop the demo naming the file"
