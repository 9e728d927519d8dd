#!/usr/bin/env bash
# Opens a demo in a real GLFW window (run under xvfb-run), presses KEY, and checks that the
# window then shows STATE, pixel for pixel as headless EGL renders it, and that this differs
# from the state before the key press.
# usage: window_key_test.sh DEMO_EXE KEY "STATE (as printed)" "--set a=b --set c=d" WORKDIR
set -euo pipefail
exe=$1 key=$2 state=$3 sets=$4 work=$5
rm -rf "$work" && mkdir -p "$work"
size=128x96

"$exe" --size "$size" --out "$work/window.png" >"$work/log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT

wait_for() { # wait_for PATTERN: until the demo's stdout shows it (10 s at most)
  for _ in $(seq 100); do grep -qF -- "$1" "$work/log" && return 0; sleep 0.1; done
  echo "window test: demo never printed '$1'; its output:" >&2; cat "$work/log" >&2; return 1
}

wait_for "state:"
wid=$(xdotool search --sync --name "gltexlab $(basename "$exe")" | head -1)
[ -n "$wid" ] || { echo "window test: no window titled 'gltexlab $(basename "$exe")'" >&2; exit 1; }
xdotool key --window "$wid" "$key"
wait_for "state: $state"
title=$(xdotool getwindowname "$wid")
echo "title after '$key': $title"
# Escape closes the window before xdotool sends the key release: its BadWindow is expected.
xdotool key --window "$wid" Escape 2>/dev/null || true
for _ in $(seq 100); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
wait $pid
trap - EXIT

case $title in *"$(echo "$state" | cut -d' ' -f1)"*) ;; *) echo "window test: title '$title' does not show $state" >&2; exit 1 ;; esac
# shellcheck disable=SC2086 # $sets is a list of --set arguments
"$exe" --headless --size "$size" $sets --out "$work/headless.png"
"$exe" --headless --size "$size" --out "$work/before.png"
cmp "$work/window.png" "$work/headless.png" || { echo "window test: the window's last frame differs from headless '$sets'" >&2; exit 1; }
if cmp -s "$work/window.png" "$work/before.png"; then
  echo "window test: the key press did not change the rendered image" >&2; exit 1
fi
echo "window test: key '$key' changed the window to '$state', identical to the headless render"
