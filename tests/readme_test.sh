#!/usr/bin/env bash
# The README's demo table (between <!-- demos:begin --> and <!-- demos:end -->) must be what
# the demos declare: fails when it is stale; ./gltexlab readme rewrites it.
# usage: readme_test.sh GT_REPORT README.md DEMO_EXE...
set -euo pipefail
report=$1 readme=$2; shift 2
describe=$(mktemp)
trap 'rm -f "$describe"' EXIT
for exe in "$@"; do "$exe" --describe >>"$describe"; done
"$report" readme "$readme" --check <"$describe"
echo "ok: $readme's demo table matches the $# demos' declarations"
