#!/usr/bin/env bash
# A shader edited while the window is open (run under xvfb-run): a good edit is picked up within
# a second and the frame shows it (byte for byte the headless render of the edited shader); a
# broken edit shows the driver's log, naming the file and line, in the overlay within a second
# while the last good program keeps drawing (the frame unchanged); mending it brings it back.
# usage: shader_reload_test.sh DEMO_EXE SHADER_DIR WORKDIR VERT FRAG
set -euo pipefail
exe=$1 shaders=$2 work=$3 vert=$4 frag=$5
name=$(basename "$exe")
rm -rf "$work" && mkdir -p "$work/shaders" "$work/shots"
size=96x96
fail() { echo "shader reload test ($name): $*" >&2; [ -f "$work/log" ] && sed 's/^/  | /' "$work/log" >&2; exit 1; }
cp "$shaders/$vert" "$shaders/$frag" "$work/shaders/"
grep -q 'gl_FragColor = .*;' "$work/shaders/$frag" || fail "$frag has no one-line gl_FragColor = ...;"
cp "$work/shaders/$frag" "$work/original.frag"
# The good edit swaps red and blue; the broken one leaves a stray operator on that line.
sed 's/gl_FragColor = \(.*\);/gl_FragColor = (\1).bgra;/' "$work/original.frag" >"$work/swapped.frag"
line=$(grep -n 'gl_FragColor = ' "$work/original.frag" | head -1 | cut -d: -f1)
sed "${line}s/;\$/ + ;/" "$work/swapped.frag" >"$work/broken.frag"

export GT_SHADER_DIR="$work/shaders"
"$exe" --size "$size" --out-dir "$work/shots" >"$work/log" 2>"$work/stderr" &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
count() { grep -c -- "$1" "$work/log" || true; }
wait_count() { # wait_count PATTERN N SECONDS: until the log has N lines matching
  local tries=$(($3 * 20))
  for _ in $(seq $tries); do [ "$(count "$1")" -ge "$2" ] && return 0; sleep 0.05; done
  fail "waited $3 s for $2 lines '$1'"
}
wait_count '^state: ' 1 10
wid=$(xdotool search --sync --name "gltexlab $name" | head -1)
[ -n "$wid" ] || fail "no window titled 'gltexlab $name'"
shots=0
shot() { # P, then a copy of the frame it wrote (the name is the state's: the next P overwrites it)
  shots=$((shots + 1))
  xdotool key --window "$wid" p
  wait_count '^wrote ' $shots 10
  cp "$(grep '^wrote ' "$work/log" | sed -n "${shots}p" | cut -c7-)" "$work/shot-$shots.png"
  last_shot="$work/shot-$shots.png"
}
# edit FILE PATTERN: replace the shader, the time until the log shows PATTERN, in ms (<= 1000)
edit() {
  local before t0 t1
  before=$(count "$2")
  t0=$(date +%s%N)
  cp "$1" "$work/shaders/$frag.tmp" && mv "$work/shaders/$frag.tmp" "$work/shaders/$frag"
  wait_count "$2" $((before + 1)) 1
  t1=$(date +%s%N)
  echo $(((t1 - t0) / 1000000))
}
shot
first=$last_shot
ms_good=$(edit "$work/swapped.frag" '^shader reloaded: ')
sleep 0.3
shot
second=$last_shot
cmp -s "$first" "$second" && fail "the good edit did not change the frame"
ms_broken=$(edit "$work/broken.frag" '^shader error: ')
wait_count "^overlay: .*shader error (the last good program keeps running).*$frag:$line:[0-9]*: .*error" 1 1
sleep 0.3
shot
third=$last_shot
cmp -s "$second" "$third" || fail "after the broken edit the frame changed: the last good program did not keep running"
# H hides the overlay; the error stays on screen.
xdotool key --window "$wid" h
wait_count '^overlay: (hidden: H shows it) | shader error' $((1)) 2
ms_mended=$(edit "$work/original.frag" '^shader error cleared')
sleep 0.3
shot
fourth=$last_shot
cmp -s "$first" "$fourth" || fail "the mended shader does not draw the first frame again"
xdotool key --window "$wid" Escape 2>/dev/null || true
for _ in $(seq 100); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
wait $pid || fail "the demo exited with status $?"
trap - EXIT
# The window's frame with the good edit equals the headless render of the edited shader.
cp "$work/swapped.frag" "$work/shaders/$frag"
state=$(grep '^state: ' "$work/log" | head -1 | cut -c8-)
sets=()
for a in $state; do [ "$a" = default ] || sets+=(--set "$a"); done
"$exe" --headless --size "$size" "${sets[@]}" --out "$work/headless.png"
cmp -s "$second" "$work/headless.png" || fail "the reloaded frame differs from the headless render of the edited shader"
grep -q "$frag:$line:" "$work/stderr" || fail "the log on stderr does not name $frag:$line"
echo "shader reload test ($name): good edit shown after ${ms_good} ms, broken edit's log ($frag:$line) after ${ms_broken} ms with the last good program running, mended after ${ms_mended} ms; the reloaded frame equals its headless render"
