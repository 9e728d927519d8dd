#!/usr/bin/env bash
# The gallery (out/index.html) as a browser shows it: headless Chromium loads it from file://
# and the page's own script marks every image that did not load. On a fixture run (a passing
# demo, a failing variant, a crashed demo with a render it never reported, a demo that exited
# with nothing): every image of every variant loads, a missing one is a labelled placeholder,
# no row wraps, every text is escaped, failures come first, the summary has its fields; and a
# deleted image is caught. With --check, the same image checks on a real run's out/.
# usage: gallery_test.sh GT_REPORT WORKDIR
#        gallery_test.sh --check OUT_DIR [SCREENSHOT.png]
set -uo pipefail
failures=0 passes=0
ok() { echo "ok: $*"; passes=$((passes + 1)); }
bad() { echo "FAIL: $*"; failures=$((failures + 1)); }
check() { # check WHAT COMMAND...
  local what=$1; shift
  if "$@"; then ok "$what"; else bad "$what"; fi
}
command -v chromium >/dev/null ||
  { echo "FAIL: chromium not installed (Debian package chromium; ./gltexlab test installs it)"; exit 1; }

# dom HTML WIDTH OUT: the DOM after load, as Chromium rendered the page WIDTH pixels wide
dom() {
  timeout 120 chromium --headless --disable-gpu --no-sandbox --user-data-dir="$profile" \
    --hide-scrollbars --window-size="$2,1000" --virtual-time-budget=10000 \
    --dump-dom "file://$1" >"$3" 2>>"$profile.log"
}
screenshot() { # screenshot HTML PNG
  timeout 120 chromium --headless --disable-gpu --no-sandbox --user-data-dir="$profile" \
    --hide-scrollbars --window-size=1500,1100 --virtual-time-budget=10000 \
    --screenshot="$2" "file://$1" >/dev/null 2>>"$profile.log"
}
# images_ok DOM: the page's script ran and found no image that failed to load
images_ok() { grep -q 'data-broken-images="0"' "$1"; }
# every_render_loaded OUT DOM: each report.csv row's render is an image that loaded
every_render_loaded() {
  local out=$1 dom=$2 csv d stem missing=0
  for csv in "$out"/*/report.csv; do
    [ -f "$csv" ] || continue
    d=$(basename "$(dirname "$csv")")
    # the stem column by name; stems hold no commas or quotes
    while read -r stem; do
      grep -qE "<img src=\"$d/$stem\.png\"[^>]*class=\"loaded\"" "$dom" ||
        { echo "  not shown or broken: $d/$stem.png"; missing=1; }
    done < <(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "stem" || $i == "file") c = i; next }
                      c { print $c }' "$csv")
  done
  [ "$missing" -eq 0 ]
}

if [ "${1:-}" = --check ]; then
  out=$(cd "${2:?usage: gallery_test.sh --check OUT_DIR [SCREENSHOT.png]}" && pwd -P) || exit 1
  profile=$(mktemp -d)
  trap 'rm -rf "$profile" "$profile.log"' EXIT
  dom "$out/index.html" 1500 "$profile/dom.html" || { echo "FAIL: chromium could not load $out/index.html"; exit 1; }
  check "$out/index.html: every image loaded ($(grep -o 'data-images-checked="[0-9]*"' "$profile/dom.html"))" images_ok "$profile/dom.html"
  check "$out/index.html: every variant's render is shown" every_render_loaded "$out" "$profile/dom.html"
  if [ -n "${3:-}" ]; then screenshot "$out/index.html" "$3" && echo "screenshot: $3"; fi
  echo "$passes passed, $failures failed"
  [ "$failures" -eq 0 ]
  exit
fi

report=$1 work=$2
case $report in /*) ;; *) report=$(pwd -P)/$report ;; esac
rm -rf "$work" && mkdir -p "$work" && work=$(cd "$work" && pwd -P)
profile=$work/chromium-profile
run=$work/run
mkdir -p "$run/out" "$run/reference_images"
png() { # png FILE R,G,B
  mkdir -p "$(dirname "$1")"
  oiiotool --pattern constant:color="$2" 24x24 3 -o "$1" || { echo "FAIL: oiiotool"; exit 1; }
}
header='demo,variant,backend,renderer,result,max_error,mean_error,psnr_db,outside,golden,render_ms,reference_ms,verify_ms,stem,reason'
# good: two passing variants, the second without a golden image (a placeholder).
o=$run/out r=$run/reference_images
printf '%s\n%s\n%s\n' "$header" \
  'good,level=one,egl,llvmpipe,pass,0.25,0.01,70.5,0,ok,3.5,1.25,2,a-one,' \
  'good,level=two,egl,llvmpipe,pass,0.5,0.02,66,0,missing,3,1,2,a-two,' >"$o/good.csv"
mkdir -p "$o/good" && mv "$o/good.csv" "$o/good/report.csv" && echo 'exit 0' >"$o/good/status"
png "$o/good/a-one.png" 0.2,0.5,0.9; png "$o/good/a-one.expected.png" 0.2,0.5,0.9
png "$o/good/a-two.png" 0.9,0.5,0.2; png "$o/good/a-two.expected.png" 0.9,0.5,0.2
png "$r/good/a-one.png" 0.2,0.5,0.9
# bad: a pass whose golden was not compared, then a failure whose reason has markup, quotes
# and commas (RFC 4180 quoted) and diff and mask images.
mkdir -p "$o/bad"
printf '%s\n%s\n%s\n' "$header" \
  'bad,level=pass,egl,llvmpipe,pass,0,0,inf,0,not compared,3,1,2,x-pass,' \
  'bad,level=fail,egl,llvmpipe,FAIL,9.5,1.5,40.25,12,FAIL,3,1,2,x-fail,"max error 9.5/255 <b>bold</b> & ""quoted"", 12 px outside"' \
  >"$o/bad/report.csv"
echo 'exit 1' >"$o/bad/status"
png "$o/bad/x-pass.png" 0.1,0.8,0.1; png "$o/bad/x-pass.expected.png" 0.1,0.8,0.1
for k in png expected.png diff.png mask.png; do png "$o/bad/x-fail.$k" 0.8,0.1,0.1; done
png "$r/bad/x-fail.png" 0.8,0.1,0.1
# crashy: one variant reported, then killed by SIGSEGV after writing the next render.
mkdir -p "$o/crashy"
printf '%s\n%s\n' "$header" 'crashy,level=one,egl,llvmpipe,pass,0,0,inf,0,ok,3,1,2,c-one,' >"$o/crashy/report.csv"
echo 'signal SIGSEGV' >"$o/crashy/status"
png "$o/crashy/c-one.png" 0.5,0.5,0.5; png "$o/crashy/c-one.expected.png" 0.5,0.5,0.5
png "$o/crashy/c-two.png" 0.7,0.7,0.2
png "$r/crashy/c-one.png" 0.5,0.5,0.5
# silent: exited 1 with no report at all.
mkdir -p "$o/silent"
echo 'exit 1' >"$o/silent/status"
printf 'silent: starting\nsilent: no EGL device <x>\n' >"$o/silent/stderr.log"

(cd "$run" && "$report" run --out out --references reference_images --backend egl --driver llvmpipe \
  --mesa 22.3.6 --total-ms 1500 good bad crashy silent) >"$work/summary.txt" 2>&1
rc=$?
want='4 demos, 5 variants: 4 pass, 1 fail; 1 demo crashed: crashy (SIGSEGV after 1 variant); 1 demo failed: silent (exit 1 with no report rows; stderr: silent: no EGL device <x>) (egl, llvmpipe) in 1500 ms'
if [ $rc -eq 1 ] && grep -qF "$want" "$work/summary.txt"; then ok "summary line: $(cat "$work/summary.txt")"
else bad "summary line (rc $rc): $(cat "$work/summary.txt"); want: $want"; fi
html=$o/index.html
[ -f "$html" ] || { bad "no out/index.html"; echo "$passes passed, $failures failed"; exit 1; }

dom "$html" 1500 "$work/dom.html" || bad "chromium could not load $html"
check "every image loaded in Chromium" images_ok "$work/dom.html"
check "16 images (renders, expected, golden, diff, mask) counted" grep -q 'data-images-checked="16"' "$work/dom.html"
check "every variant's render is shown" every_render_loaded "$o" "$work/dom.html"
for img in good/a-one.expected.png ../reference_images/good/a-one.png bad/x-fail.diff.png \
  bad/x-fail.mask.png bad/x-fail.expected.png ../reference_images/bad/x-fail.png crashy/c-two.png; do
  check "shown and loaded: $img" grep -qE "<img src=\"${img//./\\.}\"[^>]*class=\"loaded\"" "$work/dom.html"
done
check "a missing golden image is a labelled placeholder" \
  grep -qF '<div class="missing">no golden image: reference_images/good/a-two.png does not exist</div>' "$html"
check "a passing variant's absent diff is a labelled placeholder" \
  grep -qF '<div class="missing">no difference image: the variant passed</div>' "$html"
check "captions say what and whose: GL render of bad level=fail" \
  grep -qF '<figcaption><b>GL render</b><br>bad level=fail' "$html"
check "the crashed demo's unreported render has its own row" grep -qF 'data-stem="c-two"' "$html"
check "the crash is named: crashed (SIGSEGV after 1 variant)" grep -qF 'crashed (SIGSEGV after 1 variant)' "$html"
check "the silent demo's stderr, escaped" grep -qF 'silent: no EGL device &lt;x&gt;' "$html"
check "the failure's reason is escaped" \
  grep -qF 'max error 9.5/255 &lt;b&gt;bold&lt;/b&gt; &amp; &quot;quoted&quot;, 12 px outside' "$html"
no_markup() { ! grep -q "<b>bold</b>" "$html"; }
check "no markup from the report's text" no_markup
for field in demos variants passed failed crashed 'worst error' 'total time' backend driver Mesa; do
  check "summary has '$field'" grep -qF "<tr><th>$field</th>" "$html"
done
summary_values() { grep -qF "<th>Mesa</th><td>22.3.6</td>" "$html" && grep -qF "9.50/255 (bad level=fail)" "$html" &&
  grep -qF '<th>crashed</th><td class="fail">1: crashy (SIGSEGV)</td>' "$html"; }
check "summary: Mesa 22.3.6, worst error 9.50/255 (bad level=fail), crashed 1: crashy (SIGSEGV)" summary_values
# Failures first: demos with problems before the passing one, a failing row before its pass.
before() { # before A B: A occurs in the page, and before B's first occurrence
  local a b
  a=$(grep -bo -- "$1" "$html" | head -1 | cut -d: -f1)
  b=$(grep -bo -- "$2" "$html" | head -1 | cut -d: -f1)
  [ -n "$a" ] && [ -n "$b" ] && [ "$a" -lt "$b" ]
}
failures_first() {
  before '<h2>Failures</h2>' 'id="d-bad"' && before 'id="d-bad"' 'id="d-good"' &&
    before 'id="d-silent"' 'id="d-good"' && before 'data-stem="x-fail"' 'data-stem="x-pass"'
}
check "failures first: the list, then failing demos, and a failing row before its demo's passes" failures_first
# No row breaks across lines, even in a narrow window: each row's cells share one top.
sed 's|</body>|<script>window.addEventListener("load", function () { var n = 0; document.querySelectorAll(".row").forEach(function (r) { var t = r.children[0].offsetTop; for (var c of r.children) if (c.offsetTop !== t) { ++n; break; } }); document.body.setAttribute("data-wrapped-rows", String(n)); });</script></body>|' \
  "$html" >"$o/index.check.html"
dom "$o/index.check.html" 600 "$work/dom-narrow.html"
check "no row wraps in a 600 px window" grep -q 'data-wrapped-rows="0"' "$work/dom-narrow.html"
rm -f "$o/index.check.html"
# report.md: totals, each failure's reason, golden "ok" only where a golden was compared.
md=$o/report.md
check "report.md: the failure's reason" grep -qF 'max error 9.5/255 \<b>bold\</b> & "quoted", 12 px outside' "$md"
check "report.md: the crash" grep -qF '**crashy**: crashed (SIGSEGV after 1 variant)' "$md"
check "report.md: the silent demo" grep -qF '**silent**: failed (exit 1 with no report rows; stderr: silent: no EGL device \<x>)' "$md"
check "report.md: golden 'not compared' where it was not" grep -qF '| bad | level=pass | pass | 0.00 | 0.000 | inf | 0 | not compared |' "$md"
totals() { grep -qF "| variants | 5 |" "$md" && grep -qF "| crashed demos | 1 |" "$md"; }
check "report.md: totals" totals
screenshot "$html" "$work/gallery.png" && echo "screenshot of the fixture gallery: $work/gallery.png"
# The check itself: an image deleted after the page was written is caught as broken.
rm "$o/bad/x-fail.diff.png"
dom "$html" 1500 "$work/dom-broken.html"
check "a deleted image is caught (data-broken-images=1)" grep -q 'data-broken-images="1"' "$work/dom-broken.html"

# Listed Mesa defects (an expected-failure list, as tests/expected_failures.txt): a listed variant
# failing with pixels outside its bounds is an expected failure, not a failure; the same variant
# failing otherwise (a GL error, no pixel outside), an unlisted one, or another driver's listing
# still fails.
known=$work/known
mkdir -p "$known/out/defect" "$known/reference_images"
printf '%s\n%s\n%s\n' "$header" \
  'defect,n=2,egl,llvmpipe,FAIL,98,1.5,30,141,missing,3,1,2,n-2,141 pixels outside the bound' \
  'defect,n=4,egl,llvmpipe,pass,1,0.1,60,0,missing,3,1,2,n-4,' >"$known/out/defect/report.csv"
echo 'exit 0' >"$known/out/defect/status"
printf '# demo driver stem reason\ndefect llvmpipe n-2 the anisotropy is never capped\n' >"$known/list"
gallery_known() { # gallery_known LIST DRIVER: rc and summary of a run over the fixture
  (cd "$known" && "$report" run --out out --references reference_images --driver "$2" \
    --expected-failures "$1" defect) >"$work/known.txt" 2>&1
}
gallery_known "$known/list" llvmpipe
rc=$?
want='1 demo, 2 variants: 1 pass, 0 fail, 1 expected failure (Mesa defects, tests/expected_failures.txt)'
if [ $rc -eq 0 ] && grep -qF "$want" "$work/known.txt"; then ok "a listed defect: rc 0, $(cat "$work/known.txt")"
else bad "a listed defect (rc $rc, want 0): $(cat "$work/known.txt"); want: $want"; fi
check "a listed defect: the page title says pass" grep -qF '<h1>gltexlab run: <span class="pass">pass</span></h1>' "$known/out/index.html"
check "a listed defect: its row names the defect" \
  grep -qF '<div class="expected">expected failure: Mesa defect, the anisotropy is never capped</div>' "$known/out/index.html"
check "a listed defect: report.md lists it apart" grep -qF '## Expected failures (Mesa defects)' "$known/out/report.md"
gallery_known "$known/list" softpipe
rc=$?
if [ $rc -eq 1 ] && grep -qF '1 pass, 1 fail' "$work/known.txt"; then ok "listed for llvmpipe, failing on softpipe: a failure"
else bad "listed for llvmpipe, failing on softpipe (rc $rc, want 1): $(cat "$work/known.txt")"; fi
sed -i 's/,141,missing,3,1,2,n-2,141 pixels outside the bound/,0,missing,3,1,2,n-2,GL_INVALID_ENUM in glTexParameter/' \
  "$known/out/defect/report.csv"
gallery_known "$known/list" llvmpipe
rc=$?
if [ $rc -eq 1 ] && grep -qF '1 pass, 1 fail' "$work/known.txt"; then ok "a listed variant failing with a GL error: a failure"
else bad "a listed variant failing with a GL error (rc $rc, want 1): $(cat "$work/known.txt")"; fi

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
