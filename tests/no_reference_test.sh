#!/usr/bin/env bash
# A demo without reference(): every variant fails naming the reason, the run exits 1, and no
# message points at diff or mask images (they are never written without a reference).
# usage: no_reference_test.sh DEMO_EXE WORKDIR
set -uo pipefail
exe=$1 work=$2
rm -rf "$work"
mkdir -p "$(dirname "$work")" # its log sits beside it: the folder may not exist yet when this runs first
"$exe" --headless --all-variants --out-dir "$work" >"$work.log" 2>&1
rc=$?
fail() { echo "no-reference test: $*"; cat "$work.log"; exit 1; }
[ $rc -eq 1 ] || fail "exit status $rc, want 1"
[ "$(grep -c 'FAIL color=.*: no_reference_demo declares no reference()' "$work.log")" -eq 2 ] || fail "not every variant names the missing reference()"
! grep -q 'diff.png' "$work.log" || fail "points at diff images that do not exist"
[ -z "$(find "$work" -name '*.diff.png')" ] || fail "wrote diff images"
echo "no-reference test: 2 variants fail naming the missing reference(), rc 1, no diff images named"
