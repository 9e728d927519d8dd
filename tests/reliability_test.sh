#!/usr/bin/env bash
# No silent loss, no crash, every failure explained: a full disk, a forged or foreign golden
# image, leftover temporaries, a directory in the way, a long name, outputs aimed at the golden
# images and a size that does not fit in memory each get a non-zero exit and a line naming the
# file or option and the reason, and leave every file already written as it was (compared with
# copies made before). usage: reliability_test.sh DEMO_EXE WORKDIR   (DEMO_EXE: wrap_modes)
set -uo pipefail
exe=$1 work=$2
data=$(cd "$(dirname "$0")/data/png" && pwd)
rm -rf "$work" && mkdir -p "$work"
failures=0 passes=0
ok() { echo "ok: $1"; passes=$((passes + 1)); }
fail() { echo "FAIL: $1"; [ -s "$work/out" ] && sed 's/^/  out: /' "$work/out"; [ -s "$work/err" ] && sed 's/^/  err: /' "$work/err"; failures=$((failures + 1)); }

# run [LIMIT...] -- ARGS: the demo with ulimit LIMITs (e.g. -f 0: every write fails with EFBIG,
# as on a full disk; SIGXFSZ ignored so the write returns the error). stdout and stderr pass
# through pipes, which the file-size limit does not touch. Under memory limits, thread pools
# sized by the core count would make the need depend on the machine (and OpenBLAS, which
# OpenImageIO's OpenCV loads, spins in malloc at exit when its buffer does not fit): two
# llvmpipe threads, one OpenBLAS thread. Sets rc.
run() {
  local limits=()
  while [ "$1" != -- ]; do limits+=("$1"); shift; done
  shift
  { ( trap '' XFSZ; [ ${#limits[@]} -eq 0 ] || ulimit "${limits[@]}"
      LP_NUM_THREADS=2 OPENBLAS_NUM_THREADS=1 exec "$exe" "$@" ) 2>&1 1>&3 |
      cat >"$work/err"; echo "${PIPESTATUS[0]}" >"$work/rc"; } 3>&1 | cat >"$work/out"
  rc=$(cat "$work/rc")
}
# AddressSanitizer reserves terabytes of address space, so no memory limit can apply to an
# instrumented demo (build-asan): such runs go without one, or are skipped.
asan=0
readelf -d "$exe" 2>/dev/null | grep -q 'libasan' && asan=1
one_err_line() { [ "$(wc -l <"$work/err")" -eq 1 ] && grep -qE -- "$1" "$work/err"; }
no_temporaries() { [ -z "$(find "$@" -name '.gt-*.tmp' -o -name '*.png.tmp*')" ]; }
golden_run() { "$exe" --headless --all-variants --out-dir "$1" --references "$2" --update-references >/dev/null; }

# Golden images and a first set of renders and report, and copies of both.
golden_run "$work/render" "$work/golden" || { echo "FAIL: cannot make golden images"; exit 1; }
cp -r "$work/golden" "$work/golden.before"
cp -r "$work/render" "$work/render.before"
stem=wrap-repeat_filter-nearest

# 1. Full disk: --update-references and renders fail, naming the file; nothing is replaced.
run -f 0 -- --headless --all-variants --out-dir "$work/render" --references "$work/golden" --update-references
if [ "$rc" -eq 1 ] && diff -r "$work/golden" "$work/golden.before" >/dev/null &&
   diff -r "$work/render" "$work/render.before" >/dev/null &&
   grep -q "golden: not updated: $work/golden/$stem.png: cannot write: File too large" "$work/out" &&
   grep -q "FAIL wrap=repeat filter=nearest: $work/render/$stem.png: cannot write: File too large" "$work/out" &&
   one_err_line "$work/render/report.csv: cannot write: File too large" && no_temporaries "$work/golden" "$work/render"; then
  ok "full disk: golden images, renders and report.csv untouched, rc 1, files named"
else fail "full disk during --update-references (rc $rc)"; fi
run -f 0 -- --headless --out "$work/render/$stem.png"
if [ "$rc" -eq 1 ] && one_err_line "$work/render/$stem.png: cannot write: File too large" &&
   cmp -s "$work/render/$stem.png" "$work/render.before/$stem.png"; then
  ok "full disk: --out -> $(cat "$work/err")"
else fail "full disk with --out (rc $rc)"; fi

# 2. A 68-byte golden image claiming 30000x30000: refused from its header, named, at once (the
# address-space limit makes a reader that allocates first fail fast instead of taking 7 GB).
cp -r "$work/golden.before" "$work/forged"
cp "$data/forged-30000x30000.png" "$work/forged/$stem.png"
start=$(date +%s)
limit=(-v 4000000)
[ $asan -eq 1 ] && limit=()
run "${limit[@]}" -- --headless --all-variants --out-dir "$work/r2" --references "$work/forged"
if [ "$rc" -eq 1 ] && grep -q ' 7/8  pass' "$work/out" && [ $(($(date +%s) - start)) -lt 10 ] &&
   grep -q "FAIL wrap=repeat filter=nearest: golden: unreadable: $work/forged/$stem.png: claims 30000x30000 pixels" "$work/out"; then
  ok "forged size -> $(grep unreadable "$work/out")"
else fail "golden image with a forged 30000x30000 header (rc $rc)"; fi

# 3. Golden images that are not 8-bit RGB(A) PNGs say what they are.
for case in "jpeg-named.png:is a JPEG file, not a PNG" \
  "gray16.png:16-bit grayscale PNG; golden images are 8-bit RGBA PNGs written by --update-references"; do
  file=${case%%:*} want=${case#*:}
  rm -rf "$work/foreign" && cp -r "$work/golden.before" "$work/foreign" && cp "$data/$file" "$work/foreign/$stem.png"
  run -- --headless --all-variants --out-dir "$work/r3" --references "$work/foreign"
  if [ "$rc" -eq 1 ] && grep -q ' 7/8  pass' "$work/out" &&
     grep -qF "golden: unreadable: $work/foreign/$stem.png: $want" "$work/out"; then
    ok "$file as a golden image -> $want"
  else fail "$file as a golden image (rc $rc)"; fi
done

# 4. Temporaries an interrupted run left (ours: dead writer, older than the process) go on
# the next write into their directory; other files stay.
for d in "$work/golden" "$work/render"; do
  touch -d '1 hour ago' "$d/.gt-99999999-aB3dE6.tmp" "$d/$stem.png.tmp99999999" "$d/notes.tmp"
done
run -- --headless --all-variants --out-dir "$work/render" --references "$work/golden" --update-references
if [ "$rc" -eq 0 ] && no_temporaries "$work/golden" "$work/render" &&
   [ -f "$work/golden/notes.tmp" ] && [ -f "$work/render/notes.tmp" ] &&
   diff -r "$work/golden" "$work/golden.before" -x notes.tmp >/dev/null; then
  ok "stale temporaries removed, other files kept"
else fail "stale temporaries (rc $rc): $(ls -A "$work/golden" "$work/render" | tr '\n' ' ')"; fi
rm -f "$work/golden/notes.tmp" "$work/render/notes.tmp"

# 5. A directory where a render should go fails that variant with the real reason; the
# other variants and the report are still written.
rm -rf "$work/blocked" && mkdir -p "$work/blocked/wrap-repeat_filter-linear.png"
run -- --headless --all-variants --out-dir "$work/blocked" --references "$work/golden"
if [ "$rc" -eq 1 ] && grep -q ' 7/8  pass' "$work/out" &&
   grep -q "FAIL wrap=repeat filter=linear: $work/blocked/wrap-repeat_filter-linear.png: cannot replace: Is a directory" "$work/out" &&
   [ "$(find "$work/blocked" -maxdepth 1 -type f -name '*.png' ! -name '*.expected.png' | wc -l)" -eq 7 ] && [ -s "$work/blocked/report.csv" ]; then
  ok "directory in the way -> $(grep 'Is a directory' "$work/out")"
else fail "directory in the way of a render (rc $rc)"; fi

# 6. The longest legal file name (255 bytes) works.
long=$work/$(printf 'a%.0s' $(seq 251)).png
run -- --headless --out "$long"
if [ "$rc" -eq 0 ] && [ -s "$long" ] && no_temporaries "$work"; then ok "255-byte file name written"
else fail "255-byte --out name (rc $rc)"; fi

# 7. --out and --out-dir never point among golden images, however they are spelled; only
# --update-references writes there. A neighbour whose name merely starts the same is fine.
refdir=$("$exe" --help | sed -n 's/.*(default \(.*\)\/NAME).*/\1/p')
ln -sfn "$work/golden" "$work/golden-link"
for args in "--all-variants --out-dir $work/golden" "--all-variants --out-dir $work/golden/sub" \
  "--all-variants --out-dir $work/golden-link" "--all-variants --out-dir $work/render/../golden" \
  "--all-variants --out-dir $work/golden --update-references" "--out $work/golden/$stem.png" \
  "--out $work/golden-link/new.png" "--out $refdir/wrap_modes/zz-reliability-test.png"; do
  # shellcheck disable=SC2086 # the arguments are split on purpose
  run -- --headless $args --references "$work/golden"
  if [ "$rc" -eq 2 ] && one_err_line ': lies among the golden images in .*; only --update-references writes there' &&
     diff -r "$work/golden" "$work/golden.before" >/dev/null && [ ! -e "$refdir/wrap_modes/zz-reliability-test.png" ]; then
    ok "$args -> $(cat "$work/err")"
  else fail "$args (rc $rc)"; rm -f "$refdir/wrap_modes/zz-reliability-test.png"; rm -rf "$work/golden/sub"; fi
done
run -- --headless --all-variants --out-dir "$work/golden2" --references "$work/golden"
if [ "$rc" -eq 0 ]; then ok "--out-dir $work/golden2 beside the golden images accepted"
else fail "--out-dir beside the golden images refused (rc $rc)"; fi

# 8. A size whose verification cannot fit in memory is refused up front, stating the need and
# what is available; one that fits runs under the same limit.
if [ $asan -eq 1 ]; then
  echo "skip: memory limits under AddressSanitizer"
else
  run -d 3000000 -- --headless --verify --size 16384x16384
  if [ "$rc" -eq 1 ] && one_err_line '^wrap_modes: --size 16384x16384: rendering and verifying needs about [0-9.]+ GiB, only [0-9.]+ GiB is available \(ulimit -d\)'; then
    ok "16384x16384 under ulimit -d -> $(cat "$work/err")"
  else fail "16384x16384 --verify under a 3 GB data limit (rc $rc)"; fi
  run -d 3000000 -- --headless --verify --size 1024x1024 --references "$work/none"
  if [ "$rc" -eq 1 ] && [ ! -s "$work/err" ] && grep -q 'max error 0.00/255.*golden: missing' "$work/out"; then
    ok "1024x1024 --verify fits under the same limit (verified; no golden image of that size)"
  else fail "1024x1024 --verify under a 3 GB data limit (rc $rc)"; fi
fi

no_temporaries "$work" || { echo "FAIL: temporary files left behind: $(find "$work" -name '.gt-*.tmp')"; failures=$((failures + 1)); }
echo "$passes passed, $failures failed"
[ $failures -eq 0 ]
