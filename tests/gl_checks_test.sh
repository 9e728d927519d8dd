#!/usr/bin/env bash
# GL errors and requirements: a GL error in draw() fails its variant naming the call (Mesa's
# KHR_debug message) while the other variants still run; a context below the GL version a
# demo declares is refused with one line naming both versions.
# usage: gl_checks_test.sh SHIM.so WRAP_MODES_EXE GOLDEN_DIR WORKDIR
set -uo pipefail
shim=$1 exe=$2 golden=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
failures=0 passes=0
check() { if eval "$2"; then echo "ok: $1"; passes=$((passes + 1)); else echo "FAIL: $1"; cat "$work/log"; failures=$((failures + 1)); fi; }

# GL_REPEAT replaced by an invalid token: GL keeps the old state (so the image may even pass),
# raises GL_INVALID_ENUM, and the variant must fail because of it.
GT_SWAP="WRAP 0x2901 0x1234" GT_SWAP_LOG="$work/swaps" LD_PRELOAD="$shim${LD_PRELOAD:+:$LD_PRELOAD}" \
  "$exe" --headless --all-variants --out-dir "$work/error" --references "$golden" >"$work/log" 2>&1
rc=$?
check "a GL error fails the variant naming the call (rc $rc)" \
  "[ $rc -eq 1 ] && grep -q 'FAIL wrap=repeat filter=nearest: GL error in draw(): GL_INVALID_ENUM in glTexParameter' '$work/log'"
# The two wrap=repeat variants fail; the other six run and pass.
check "the variants without the error still run" "grep -qE '^wrap_modes +6/8 +pass' '$work/log'"

MESA_GL_VERSION_OVERRIDE=1.3 "$exe" --headless >"$work/log" 2>&1
rc=$?
check "GL 1.3 refused for a GL 1.4 demo (rc $rc)" \
  "[ $rc -eq 1 ] && [ \$(wc -l <'$work/log') -eq 1 ] && grep -q 'needs OpenGL 1.4; this context has 1.3' '$work/log'"
echo "$passes passed, $failures failed"
[ $failures -eq 0 ]
