#!/usr/bin/env bash
# A demo in a real GLFW window (run under xvfb-run), used as a student would: press every
# option's key in turn; after each press the window must show the new state in its title and
# overlay, its frame must change, and the frame (written with P) must equal, byte for byte, the
# headless render of that state. Also: --frames N makes even a static demo exit, and H, V, R
# do what the overlay says. The window starts with --paused: an animated demo then shows
# headless frame 1 until Space; a second window checks that it animates after Space and that R
# brings frame 1 back.
# usage: window_test.sh DEMO_EXE WORKDIR [WxH]   (default 128x96, a 4:3 window)
set -euo pipefail
exe=$1 work=$2
name=$(basename "$exe")
rm -rf "$work" && mkdir -p "$work"
size=${3:-128x96}
fail() { echo "window test ($name): $*" >&2; [ -f "$work/log" ] && sed 's/^/  | /' "$work/log" >&2; exit 1; }

# --frames N counts drawn frames: a static demo must not wait for input forever.
timeout 20 "$exe" --size 64x48 --frames 3 >/dev/null 2>&1 || fail "--frames 3 did not exit by itself (rc $?)"

"$exe" --size "$size" --paused --out-dir "$work" >"$work/log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT

count() { grep -c -- "$1" "$work/log" || true; }
wait_count() { # wait_count PATTERN N: until the log has N lines matching (10 s at most)
  for _ in $(seq 100); do [ "$(count "$1")" -ge "$2" ] && return 0; sleep 0.1; done
  fail "waited for $2 lines '$1'"
}

wait_count '^state: ' 1
wid=$(xdotool search --sync --name "gltexlab $name" | head -1)
[ -n "$wid" ] || fail "no window titled 'gltexlab $name'"
press() { xdotool key --window "$wid" "$1"; }

shots=1
press p
wait_count '^wrote ' $shots
# Every option's key, as --describe lists them ("<tab>name [K]: ...").
keys=$("$exe" --describe | sed -n 's/^\t[^ ]* \[\(.\)\]:.*/\1/p' | tr 'A-Z' 'a-z')
for key in $keys; do
  states=$(count '^state: ') overlays=$(count '^overlay: ')
  press "$key"
  wait_count '^state: ' $((states + 1))
  wait_count '^overlay: ' $((overlays + 1))
  shots=$((shots + 1))
  press p
  wait_count '^wrote ' $shots
done
title=$(xdotool getwindowname "$wid")

# H hides the overlay and V shows the reference: both print what they did.
overlays=$(count '^overlay: ')
press v
wait_count '^overlay: .*view: reference ideal' 1
press h
sleep 0.3
press h
wait_count '^overlay: ' $((overlays + 2))
# R resets every option: the state printed first comes back.
first=$(grep -m1 '^state: ' "$work/log")
press r
for _ in $(seq 100); do [ "$(tail -n 30 "$work/log" | grep '^state: ' | tail -1)" = "$first" ] && break; sleep 0.1; done
[ "$(grep '^state: ' "$work/log" | tail -1)" = "$first" ] || fail "R did not reset to '$first'"
# Escape closes the window before xdotool sends the key release: its BadWindow is expected.
press Escape 2>/dev/null || true
for _ in $(seq 100); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
wait $pid || fail "the demo exited with status $?"
trap - EXIT

last_state=$(grep '^state: ' "$work/log" | sed -n "$((shots))p" | cut -c8-)
case $title in *"$(echo "$last_state" | cut -d' ' -f1)"*) ;; *) fail "title '$title' does not show '$last_state'" ;; esac

# Each screenshot: the state it shows, rendered headless, byte for byte; each differs from
# the one before it (the key changed what the window shows).
prev=
k=0
grep '^wrote ' "$work/log" | cut -c7- | while read -r shot; do
  k=$((k + 1))
  state=$(grep '^state: ' "$work/log" | sed -n "${k}p" | cut -c8-)
  sets=()
  for a in $state; do [ "$a" = default ] || sets+=(--set "$a"); done
  "$exe" --headless --size "$size" "${sets[@]}" --out "$work/headless-$k.png"
  cmp -s "$shot" "$work/headless-$k.png" || fail "the window's frame for '$state' differs from the headless render ($shot, $work/headless-$k.png)"
  if [ -n "$prev" ] && cmp -s "$shot" "$prev"; then fail "pressing a key did not change the frame (now '$state')"; fi
  prev=$shot
done
# Resizing keeps the demo's aspect (letterboxed): a 2:1 window shows a 96x96 frame of a 1:1
# demo, 128x96 of a 4:3 one. The frame written with P is the frame, not the window.
"$exe" --size "$size" --paused --out-dir "$work/resized" >"$work/log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
mkdir -p "$work/resized"
wait_count '^state: ' 1
wid=$(xdotool search --sync --name "gltexlab $name" | head -1)
xdotool windowsize --sync "$wid" 256 96 || fail "xdotool could not resize the window"
sleep 0.5
press p
wait_count '^wrote ' 1
press Escape 2>/dev/null || true
wait $pid || fail "the demo exited with status $? after a resize"
trap - EXIT
dims=$(oiiotool --info "$(grep -m1 '^wrote ' "$work/log" | cut -c7-)" | sed -n 's/.* : *\([0-9]*\) x *\([0-9]*\),.*/\1 \2/p')
read -r fw fh <<<"$dims"
want_w=$((96 * ${size%x*} / ${size#*x})) # 96 high: every size here is at most 256:96 wide
[ "$fw" -eq "$want_w" ] && [ "$fh" -eq 96 ] || fail "after resizing to 256x96 the frame is ${fw}x${fh}, not ${want_w}x96 (the aspect of $size)"


# An animated demo (its overlay offers "Space pause"): Space runs the animation, so the frame
# after half a second of it differs from frame 1; R while paused shows frame 1 again, byte for
# byte the headless frame 1 (reset() restarts the animation).
animated=""
if grep -q '^overlay: .*Space pause' "$work/log"; then
  animated="; it animates after Space and R restarts it at frame 1"
  mkdir -p "$work/animated"
  "$exe" --headless --size "$size" --out "$work/animated/frame-1.png"
  "$exe" --size "$size" --paused --out-dir "$work/animated" >"$work/log" 2>&1 &
  pid=$!
  trap 'kill $pid 2>/dev/null || true' EXIT
  wait_count '^overlay: .*paused (Space)' 1
  wid=$(xdotool search --sync --name "gltexlab $name" | head -1)
  # Half a second of animation, paused again; a cyclic animation may come back to frame 1
  # (render_to_texture's square every 56 steps), so up to three tries, each further on.
  shots=0 moved=0
  for try in 1 2 3; do
    pauses=$(count '^overlay: .*paused (Space)') overlays=$(count '^overlay: ')
    press space
    wait_count '^overlay: ' $((overlays + 1))
    sleep 0.$((3 + 2 * try))
    press space
    wait_count '^overlay: .*paused (Space)' $((pauses + 1))
    shots=$((shots + 1))
    press p
    wait_count '^wrote ' $shots
    sleep 0.3 # the frame that wrote it prints its overlay too (it matches 'paused')
    cp "$(grep '^wrote ' "$work/log" | sed -n "${shots}p" | cut -c7-)" "$work/animated/ran-$try.png" # one name per state
    cmp -s "$work/animated/ran-$try.png" "$work/animated/frame-1.png" || { moved=1; break; }
  done
  press r
  sleep 0.3
  shots=$((shots + 1))
  press p
  wait_count '^wrote ' $shots
  press Escape 2>/dev/null || true
  wait $pid || fail "the demo exited with status $? after Space and R"
  trap - EXIT
  restarted=$(grep '^wrote ' "$work/log" | sed -n "${shots}p" | cut -c7-)
  [ $moved -eq 1 ] || fail "after Space the frame stayed frame 1 in three tries ($work/animated/ran-*.png)"
  cmp -s "$restarted" "$work/animated/frame-1.png" || fail "after R the frame is not frame 1 ($restarted, $work/animated/frame-1.png)"
fi

echo "window test ($name): $(echo "$keys" | wc -w) option keys, each changed title, overlay and frame; every frame equals its headless render; --frames, H, V, R and resizing work$animated"
