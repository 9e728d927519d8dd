#!/usr/bin/env bash
# The driver script (./gltexlab) on a scratch project whose demos are stand-ins: shell scripts
# that write report.csv and PNGs as the demo executables do, or crash, or report nothing, or
# wait; and C files that do not build. Checks the build's diagnostics, a build/ copied from
# another checkout, the summary of crashed and silent demos, the lock between two runs, the
# arguments of every command, the progress line on a terminal, readme and new.
# usage: driver_test.sh SOURCE_ROOT WORKDIR GT_REPORT
#   SOURCE_ROOT: the checkout whose gltexlab is tested; GT_REPORT: a built gt_report.
set -uo pipefail
src=$(cd "$1" && pwd -P) work=$2 report=$3
case $report in /*) ;; *) report=$(pwd -P)/$report ;; esac
rm -rf "$work" && mkdir -p "$work" && work=$(cd "$work" && pwd -P)
unset GLTEXLAB_LOCK_HELD CI DISPLAY
export GLTEXLAB_NO_INSTALL=1
failures=0 passes=0
ok() { echo "ok: $*"; passes=$((passes + 1)); }
bad() { echo "FAIL: $*"; failures=$((failures + 1)); }

# drive TREE TAG ARGS...: ./gltexlab ARGS in TREE; stdout, stderr in $work/TAG.out, .err; $rc
drive() {
  local tree=$1 tag=$2; shift 2
  (cd "$tree" && timeout 300 ./gltexlab "$@") >"$work/$tag.out" 2>"$work/$tag.err" </dev/null
  rc=$?
}
check() { # check WHAT COMMAND...: ok if COMMAND succeeds
  local what=$1; shift
  if "$@"; then ok "$what"; else bad "$what"; fi
}
show_output() { echo "  stdout:"; sed 's/^/    /' "$work/$1.out"; echo "  stderr:"; sed 's/^/    /' "$work/$1.err"; }
# expect TAG WANT_RC ERE WHAT: rc, and ERE in stdout or stderr
expect() {
  local tag=$1 want=$2 pattern=$3 what=$4
  if [ "$rc" -eq "$want" ] && grep -qE -- "$pattern" "$work/$tag.out" "$work/$tag.err"; then
    ok "$what"
  else
    bad "$what (rc $rc, want $want; want output matching: $pattern)"; show_output "$tag"
  fi
}
# expect_error TAG ERE WHAT: exit 2 and exactly one line on stderr, matching ERE
expect_error() {
  local tag=$1 pattern=$2 what=$3 lines
  lines=$(wc -l <"$work/$tag.err")
  if [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && grep -qE -- "$pattern" "$work/$tag.err"; then
    ok "$what -> $(cat "$work/$tag.err")"
  else
    bad "$what (rc $rc, want 2 and one line on stderr matching: $pattern; got $lines lines)"; show_output "$tag"
  fi
}

# ---------------------------------------------------------------------------------------------
# The scratch project: the tested gltexlab and CMakePresets.json, a CMakeLists.txt that turns
# demos/NAME.c into an executable and any other NAME into a copy of demos/fake_demo.sh, and a
# gt_report target that copies the one given.
tree=$work/tree
mkdir -p "$tree/demos" "$tree/fixtures" "$tree/common" "$tree/reference_images"
cp "$src/gltexlab" "$src/CMakePresets.json" "$tree/"
[ ! -f "$src/common/report.sh" ] || cp "$src/common/report.sh" "$tree/common/"
sed "s|@GT_REPORT@|$report|g" >"$tree/CMakeLists.txt" <<'EOF'
cmake_minimum_required(VERSION 3.20)
project(fake_gltexlab LANGUAGES C)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/demos)
file(STRINGS demos/demos.txt lines)
foreach(line IN LISTS lines)
  string(STRIP "${line}" name)
  if(name STREQUAL "" OR name MATCHES "^#")
    continue()
  endif()
  if(EXISTS ${CMAKE_SOURCE_DIR}/demos/${name}.c)
    add_executable(${name} demos/${name}.c)
  elseif(EXISTS ${CMAKE_SOURCE_DIR}/demos/${name}.quiet)
    add_custom_target(${name} ALL COMMAND sh -c "echo '${name}: this step stopped'; exit 3")
  else()
    set(exe ${CMAKE_BINARY_DIR}/demos/${name})
    add_custom_command(OUTPUT ${exe} COMMAND ${CMAKE_COMMAND} -E copy
      ${CMAKE_SOURCE_DIR}/demos/fake_demo.sh ${exe} DEPENDS ${CMAKE_SOURCE_DIR}/demos/fake_demo.sh)
    add_custom_target(${name} ALL DEPENDS ${exe})
  endif()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS demos/demos.txt)
set(report ${CMAKE_BINARY_DIR}/common/report/gt_report)
add_custom_command(OUTPUT ${report} COMMAND ${CMAKE_COMMAND} -E copy @GT_REPORT@ ${report}
  DEPENDS @GT_REPORT@)
add_custom_target(gt_report ALL DEPENDS ${report})
enable_testing()
add_test(NAME unit.fake COMMAND ${CMAKE_COMMAND} -E echo the stand-in test)
set_tests_properties(unit.fake PROPERTIES LABELS unit)
EOF
cat >"$tree/demos/fake_demo.sh" <<'EOF'
#!/usr/bin/env bash
# A stand-in demo: two variants (level=low, level=high); demos/NAME.mode says how it behaves.
set -euo pipefail
version=1
name=$(basename "$0")
root=$(cd "$(dirname "$0")/../.." && pwd)
mode=$(cat "$root/demos/$name.mode" 2>/dev/null || echo pass)
out=""
while [ $# -gt 0 ]; do
  case $1 in
    --describe) printf '%s\tStand-in %s | v%s\n\tlevel [L]: low high\n' "$name" "$name" "$version"; exit 0 ;;
    --out-dir) out=$2; shift ;;
    --backend | --references) shift ;;
    --out) cp "$root/fixtures/render.png" "$2"; exit 0 ;;
    --headless | --all-variants | --update-references) ;;
    *) echo "$name: $1: unknown option" >&2; exit 2 ;;
  esac
  shift
done
mkdir -p "$out"
if [ "$mode" = norows ]; then echo "$name: cannot create an EGL context: no device" >&2; exit 1; fi
csv=$out/report.csv
echo 'demo,variant,backend,renderer,result,max_error,mean_error,psnr_db,outside,golden,render_ms,reference_ms,verify_ms,stem,reason' >"$csv"
render() { cp "$root/fixtures/render.png" "$out/$1.png"; cp "$root/fixtures/render.png" "$out/$1.expected.png"; }
row() { # row STEM RESULT MAX_ERROR REASON(already quoted)
  render "$1"
  echo "$name,level=${1#level-},egl,llvmpipe,$2,$3,0.1,50,0,ok,1,1,1,$1,$4" >>"$csv"
}
case $mode in
  pause) sleep 1 ;;
  slow)
    render level-low
    echo $$ >"$out/owner"
    touch "$root/slow.started"
    for _ in $(seq 300); do [ -e "$root/slow.go" ] && break; sleep 0.1; done
    [ -f "$out/level-low.png" ] && [ "$(cat "$out/owner" 2>/dev/null)" = $$ ] ||
      { echo "$name: another run deleted or replaced its files while it ran" >&2; exit 1; } ;;
esac
row level-low pass 0.5 ""
case $mode in
  crash) render level-high; kill -SEGV $$ ;;
  fail)
    row level-high FAIL 12.5 '"max error 12.5/255, 3 pixels outside the ""bound"""'
    cp "$root/fixtures/render.png" "$out/level-high.diff.png"
    cp "$root/fixtures/render.png" "$out/level-high.mask.png"
    printf '%-16s  1/2  pass  version %s\n  FAIL level=high: max error 12.5/255\n' "$name" "$version"
    exit 1 ;;
esac
row level-high pass 0.25 ""
printf '%-16s  2/2  pass  version %s\n' "$name" "$version"
EOF
chmod +x "$tree/demos/fake_demo.sh" "$tree/gltexlab"
printf '# stand-ins\nalpha\nbeta\n' >"$tree/demos/demos.txt"
oiiotool --pattern constant:color=0.2,0.6,0.9 16x16 3 -o "$tree/fixtures/render.png" ||
  { echo "FAIL: oiiotool cannot make the fixture image"; exit 1; }
for d in alpha beta; do
  mkdir -p "$tree/reference_images/$d"
  cp "$tree/fixtures/render.png" "$tree/reference_images/$d/level-low.png"
  cp "$tree/fixtures/render.png" "$tree/reference_images/$d/level-high.png"
done
printf '# stand-in\n\nintro\n\n<!-- demos:begin -->\n| old table |\n<!-- demos:end -->\n\nafter\n' >"$tree/README.md"
mode() { echo "$2" >"$tree/demos/$1.mode"; }

# ---------------------------------------------------------------------------------------------
drive "$tree" run-pass run
expect run-pass 0 'gltexlab run: 2 demos, 4 variants: 4 pass, 0 fail' "run: two passing demos"

# A demo killed by a signal: crashed, with the signal's name, in the summary, report and gallery.
mode beta crash
drive "$tree" run-crash run
expect run-crash 1 '^\[2/2\] beta: crashed \(SIGSEGV\) after 1 variant$' "run: the crashed demo's own line"
if grep -q 'Segmentation fault' "$work/run-crash.err"; then bad "run: bash's own crash message leaked"; else ok "run: no bash crash message"; fi
expect run-crash 1 'gltexlab run: 2 demos, 3 variants: 3 pass, 0 fail; 1 demo crashed: beta \(SIGSEGV after 1 variant\)' "run: a crashed demo is named with its signal in the summary"
if grep -qF 'crashed (SIGSEGV after 1 variant)' "$tree/out/report.md" 2>/dev/null &&
  grep -q 'SIGSEGV' "$tree/out/index.html" 2>/dev/null &&
  grep -q 'src="beta/level-high.png"' "$tree/out/index.html" 2>/dev/null; then
  ok "run: report.md and index.html say crashed (SIGSEGV); the partial render is shown"
else
  bad "run: the crash is not in out/report.md or out/index.html, or its partial render is not shown"
fi

# A demo that exits 1 with no rows: failed, with the last line of its stderr.
mode beta norows
drive "$tree" run-norows run
expect run-norows 1 'gltexlab run: 2 demos, 2 variants: 2 pass, 0 fail; 1 demo failed: beta \(exit 1 with no report rows; stderr: beta: cannot create an EGL context' \
  "run: a demo that reports nothing is failed with its stderr's last line"
check "run: report.md has the silent demo's stderr" grep -q 'cannot create an EGL context' "$tree/out/report.md"

# A failing variant: its reason (quoted in the CSV: commas and quotes) reaches report.md whole.
mode beta pass
mode alpha fail
drive "$tree" run-fail run
expect run-fail 1 'gltexlab run: 2 demos, 4 variants: 3 pass, 1 fail' "run: a failing variant is counted"
check "run: report.md has the failure's reason with its comma and quotes" \
  grep -qF 'max error 12.5/255, 3 pixels outside the "bound"' "$tree/out/report.md"
rm -f "$tree/demos/alpha.mode"

# On a terminal, a status line names the running demo; elsewhere no control characters.
mode alpha pause
(cd "$tree" && timeout 300 script -qec "./gltexlab run" /dev/null) >"$work/run-tty.out" 2>&1 </dev/null
if grep -q $'\r' "$work/run-tty.out" && grep -q '\[1/2\] alpha: running' "$work/run-tty.out" &&
  grep -q '\[1/2\] alpha  *2/2  pass' "$work/run-tty.out"; then
  ok "run on a terminal: a status line names the running demo, then its line"
else
  bad "run on a terminal: no status line of the running demo"; sed 's/^/    /' "$work/run-tty.out" | cat -v
fi
drive "$tree" run-notty run
if [ "$rc" -eq 0 ] && ! grep -q $'\r' "$work/run-notty.out" && grep -q '^\[1/2\] alpha  *2/2  pass' "$work/run-notty.out"; then
  ok "run without a terminal: one line a demo, no status line"
else
  bad "run without a terminal (rc $rc)"; show_output run-notty
fi
rm -f "$tree/demos/alpha.mode"

# Two runs in one tree: the second waits for the first and deletes nothing it writes.
mode alpha slow
rm -f "$tree/slow.started" "$tree/slow.go"
(cd "$tree" && timeout 300 ./gltexlab run) >"$work/lock1.out" 2>"$work/lock1.err" </dev/null &
pid1=$!
for _ in $(seq 300); do [ -e "$tree/slow.started" ] && break; sleep 0.1; done
(cd "$tree" && timeout 300 ./gltexlab run) >"$work/lock2.out" 2>"$work/lock2.err" </dev/null &
pid2=$!
sleep 2
touch "$tree/slow.go"
wait $pid1; rc1=$?
wait $pid2; rc2=$?
if [ $rc1 -eq 0 ] && [ $rc2 -eq 0 ] && grep -q 'waiting for gltexlab run (pid [0-9]*) to finish in this tree' "$work/lock2.err"; then
  ok "two runs in one tree: the second waited ($(head -1 "$work/lock2.err")), both passed"
else
  bad "two runs in one tree: rc $rc1 and $rc2"
  for f in lock1.out lock1.err lock2.out lock2.err; do echo "  $f:"; sed 's/^/    /' "$work/$f"; done
fi
rm -f "$tree/demos/alpha.mode" "$tree/slow.started" "$tree/slow.go"

# A build/ copied from another checkout: detected, reconfigured for this one, built from its
# sources (the stand-in's version 2), not the other's.
tree2=$work/tree-copy
cp -a "$tree" "$tree2"
sed -i 's/^version=1$/version=2/' "$tree2/demos/fake_demo.sh"
drive "$tree2" run-copy run
home=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$tree2/build/CMakeCache.txt" 2>/dev/null)
if [ "$rc" -eq 0 ] && grep -q "build/ was configured for $tree, not this checkout ($tree2); reconfiguring" "$work/run-copy.err" &&
  [ "$home" = "$tree2" ] && grep -q 'alpha .*version 2' "$work/run-copy.out"; then
  ok "a copied build/ is detected and reconfigured for the copy"
else
  bad "a copied build/ (rc $rc, CMAKE_HOME_DIRECTORY $home)"; show_output run-copy
fi

# Build diagnostics: the compiler's own lines, not only collect2's; the log's path.
cat >"$tree2/demos/broken.c" <<'EOF'
#include <stdio.h>
int main(void) {
    prinf("hello\n");
    return 0;
}
EOF
printf 'alpha\nbroken\n' >"$tree2/demos/demos.txt"
drive "$tree2" build-broken run
expect build-broken 1 'broken\.c:3:[0-9]+: .*implicit declaration of function .prinf' "build error: the compiler's file:line diagnostic is shown"
check "build error: the log's path is named" grep -q 'build/build.log' "$work/build-broken.err"
# A step that fails without the word 'error': still its output and the log's path.
rm "$tree2/demos/broken.c"
touch "$tree2/demos/quiet.quiet"
printf 'alpha\nquiet\n' >"$tree2/demos/demos.txt"
drive "$tree2" build-quiet run
if [ "$rc" -eq 1 ] && grep -q "^quiet: this step stopped" "$work/build-quiet.err" && grep -q 'build/build.log' "$work/build-quiet.err"; then
  ok "a build that fails without an 'error' line shows its failing step and the log"
else
  bad "a build that fails without an 'error' line (rc $rc)"; show_output build-quiet
fi

# Arguments: exact demo names, each command's --help, no ignored arguments, one-line errors.
drive "$tree" show-pattern show 'a.*'
expect_error show-pattern "show 'a\.\*': no such demo; demos: alpha beta" "show 'a.*' is not a pattern"
drive "$tree" show-help show --help
expect show-help 0 '^usage: \./gltexlab show NAME' "show --help prints show's usage"
drive "$tree" show-opt show -x
expect_error show-opt "show -x: the demo's name comes first" "show -x"
drive "$tree" list-arg list extra
expect_error list-arg "list takes no arguments \(got 'extra'\)" "list refuses arguments"
drive "$tree" test-word test unit
expect_error test-word "test: 'unit' is not an option .*-L unit" "test refuses a bare word"
drive "$tree" test-label test -L unti
expect_error test-label "test -L unti: no such label; labels: unit snapshot stress window" "test -L with an unknown label"
drive "$tree" test-opt test --bogus
expect_error test-opt "test --bogus: unknown option" "test refuses unknown options"
drive "$tree" test-j test -j x
expect_error test-j "test -j 'x': expected a whole number" "test -j x"
drive "$tree" test-unit test -L unit
expect test-unit 0 '100% tests passed' "test -L unit runs the selected tests"
drive "$tree" test-passthrough test -- -N
expect test-passthrough 0 'unit\.fake' "test -- -N goes to ctest as it is"
drive "$tree" help --help
if [ "$rc" -eq 0 ] && grep -q '^usage: \./gltexlab COMMAND' "$work/help.out" && ! grep -qE 'set -euo|^#' "$work/help.out"; then
  ok "--help prints the usage and no line of the script"
else
  bad "--help (rc $rc)"; show_output help
fi
drive "$tree" help-run help run
expect help-run 0 '^usage: \./gltexlab run ' "help run"
drive "$tree" unknown frobnicate
expect_error unknown "unknown command 'frobnicate'; commands: " "an unknown command"
drive "$tree" run-opt run --bogus
expect_error run-opt "run: unknown option --bogus; valid: " "run --bogus"
drive "$tree" run-backend run --backend vulkan
expect_error run-backend "run --backend 'vulkan': valid: egl, osmesa" "run --backend vulkan"

# readme: --check fails on a stale table, readme rewrites it and nothing else.
drive "$tree" readme-stale readme --check
expect readme-stale 1 'README.md: the demo table is stale .*run \./gltexlab readme' "readme --check fails on a stale table"
drive "$tree" readme-write readme
# shellcheck disable=SC2016 # backquotes of markdown
want='| `alpha` | Stand-in alpha \| v1 | level [L]: `low`, `high` |'
if [ "$rc" -eq 0 ] && grep -qF -- "$want" "$tree/README.md" && grep -q '^intro$' "$tree/README.md" &&
  grep -q '^after$' "$tree/README.md" && ! grep -q 'old table' "$tree/README.md"; then
  ok "readme writes the table from --describe between the markers"
else
  bad "readme (rc $rc)"; show_output readme-write; cat "$tree/README.md"
fi
drive "$tree" readme-fresh readme --check
expect readme-fresh 0 'README.md: the demo table is up to date' "readme --check passes on a fresh table"

# contact-sheet: one labelled tile a demo (the first variant), in docs/images.
drive "$tree" contact contact-sheet
if [ "$rc" -eq 0 ] && oiiotool --info "$tree/docs/images/contact_sheet.png" 2>/dev/null | grep -q '520 x  300'; then
  ok "contact-sheet writes docs/images/contact_sheet.png, two 256x300 tiles"
else
  bad "contact-sheet (rc $rc)"; show_output contact; oiiotool --info "$tree/docs/images/contact_sheet.png"
fi

# new: in a scratch copy of the source tree (its tracked files, no build).
copy=$work/source-copy
mkdir -p "$copy"
if git -C "$src" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  (cd "$src" && git ls-files -z | xargs -0 cp --parents -t "$copy")
else
  cp -r "$src/gltexlab" "$src/demos" "$src/CMakeLists.txt" "$src/common" "$src/tests" "$copy/"
fi
cp "$src/gltexlab" "$copy/gltexlab" # the one under test, committed or not
if [ ! -f "$copy/demos/template.c.in" ]; then # a stand-in until the real template exists
  printf '/* @NAME@: @TITLE@ */\nstatic const char *name = "@NAME@", *title = "@TITLE@";\n' >"$copy/demos/template.c.in"
fi
cp "$copy/demos/demos.txt" "$work/demos.txt.before"
drive "$copy" new-ok new --no-build mipmaps --title 'Mipmaps: "pyramids" & \ levels'
if [ "$rc" -eq 0 ] && [ -f "$copy/demos/mipmaps.c" ] && grep -q '"mipmaps"' "$copy/demos/mipmaps.c" &&
  grep -qF 'Mipmaps: \"pyramids\" & \\ levels' "$copy/demos/mipmaps.c" && ! grep -qE '@(NAME|TITLE)@' "$copy/demos/mipmaps.c" &&
  [ "$(tail -n 1 "$copy/demos/demos.txt")" = mipmaps ] &&
  [ "$(head -n -1 "$copy/demos/demos.txt")" = "$(cat "$work/demos.txt.before")" ]; then
  ok "new mipmaps --title ...: demos/mipmaps.c from the template, mipmaps appended to demos.txt"
else
  bad "new mipmaps (rc $rc)"; show_output new-ok; cat "$copy/demos/mipmaps.c" 2>/dev/null; cat "$copy/demos/demos.txt"
fi
drive "$copy" new-default new --no-build texture_objects
if [ "$rc" -eq 0 ] && grep -q '"Texture objects"' "$copy/demos/texture_objects.c"; then
  ok "new without --title: the title from the name"
else
  bad "new texture_objects (rc $rc)"; show_output new-default
fi
cp "$copy/demos/demos.txt" "$work/demos.txt.before"
n_files=$(find "$copy/demos" -type f | wc -l)
refuse() { # refuse WHAT ERE ARGS...
  local what=$1 pattern=$2; shift 2
  drive "$copy" new-refused new "$@"
  expect_error new-refused "$pattern" "new refuses $what"
}
refuse "upper case" "new 'Mipmap': a demo name is a lower-case C identifier" Mipmap
refuse "a leading digit" "new '2d': a demo name is a lower-case C identifier" 2d
refuse "a dash" "new 'a-b': a demo name is a lower-case C identifier" a-b
refuse "a C keyword" "new 'int': a reserved name" int
refuse "the template's name" "new 'template': a reserved name" template
refuse "the harness's prefix" "new 'gt_x': the prefixes gt_ and gltexlab" gt_x
refuse "an existing demo" "new 'mipmaps': an existing demo" mipmaps
refuse "an existing target" "new 'ref_tests': a build target of that name exists" ref_tests
refuse "no name" "new needs a demo name" --title x
refuse "two names" "new: one demo name, got 'a' and 'b'" a b
refuse "--title without a value" "new --title: needs a value" ok --title
refuse "a title with a line break" "new --title: no line breaks" ok --title $'two\nlines'
refuse "an unknown option" "new --bogus: unknown option" ok --bogus
if cmp -s "$copy/demos/demos.txt" "$work/demos.txt.before" && [ "$(find "$copy/demos" -type f | wc -l)" -eq "$n_files" ]; then
  ok "refused names change nothing"
else
  bad "a refused name changed demos/"
fi
check "new builds nothing" test ! -e "$copy/build"

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
