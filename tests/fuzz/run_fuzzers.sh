#!/usr/bin/env bash
# Builds the libFuzzer targets (preset fuzz: clang, build-fuzz/) and runs each for SECONDS
# (default 60) on a scratch copy of its stored inputs. A crasher is left in build-fuzz/crashes/:
# keep it under tests/fuzz/corpus/TARGET/ (named for what it found) so the replay test
# (unit.fuzz_replay.*) guards the fix. usage: tests/fuzz/run_fuzzers.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
mkdir -p build-fuzz/crashes
status=0
for target in png cli; do
  work=build-fuzz/corpus-$target
  mkdir -p "$work"
  cp tests/fuzz/corpus/$target/* "$work"/
  [ "$target" = png ] && cp tests/data/png/* "$work"/
  build-fuzz/tests/fuzz/fuzz_$target "$work" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=4096 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix=build-fuzz/crashes/$target- 2>build-fuzz/fuzz_$target.log || status=1
  grep -E '^(Done|stat::number_of_executed_units)' build-fuzz/fuzz_$target.log || true
done
ls build-fuzz/crashes
exit $status
