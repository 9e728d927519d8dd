#!/usr/bin/env bash
# GALLIUM_DRIVER naming a driver the backends cannot use: exit status 1 (not a signal: Mesa's
# OSMesa used to crash with SIGSEGV) and exactly one line on stderr that names the variable
# and says how to fix it, on both backends. Valid settings (softpipe, llvmpipe, empty = unset)
# still render without a word on stderr.
# usage: backend_env_test.sh DEMO_EXE WORKDIR   (DEMO_EXE: wrap_modes)
set -uo pipefail
exe=$1 work=$2
name=$(basename "$exe")
rm -rf "$work" && mkdir -p "$work"
failures=0 passes=0

# run BACKEND VALUE: the demo headless under GALLIUM_DRIVER=VALUE; sets rc and lines
run() {
  GALLIUM_DRIVER=$2 "$exe" --headless --backend "$1" --size 16x16 >"$work/out" 2>"$work/err"
  rc=$?
  lines=$(wc -l <"$work/err")
}

report() { # report OK DESCRIPTION
  if [ "$1" = yes ]; then
    echo "ok: $2 -> rc $rc: $(cat "$work/err")"; passes=$((passes + 1))
  else
    echo "FAIL: $2 -> rc $rc, stderr ($lines lines):"; cat "$work/err"; failures=$((failures + 1))
  fi
}

fix='unset GALLIUM_DRIVER or set it to one of them'
for backend in osmesa egl; do
  # LLVMPIPE: Mesa compares the name exactly, so the wrong case is as unknown as a typo.
  for value in nosuchdriver LLVMPIPE; do
    run "$backend" "$value"
    ok=no
    [ "$rc" -eq 1 ] && [ "$lines" -eq 1 ] &&
      grep -qxF "$name: GALLIUM_DRIVER=$value: this Mesa's software rasterizers are llvmpipe and softpipe; $fix" "$work/err" &&
      ok=yes
    report $ok "--backend $backend GALLIUM_DRIVER=$value"
  done
  for value in softpipe llvmpipe ''; do
    run "$backend" "$value"
    ok=no
    [ "$rc" -eq 0 ] && [ "$lines" -eq 0 ] && ok=yes
    report $ok "--backend $backend GALLIUM_DRIVER='$value'"
  done
done

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
