#!/usr/bin/env bash
# Runs a command under its own Xvfb server (CI starts none): picks a free display number, waits for the
# server, runs the command with DISPLAY set and a private XDG_CONFIG_HOME, and stops the server.
set -u
if ! command -v Xvfb >/dev/null; then
  echo "with_xvfb.sh: Xvfb is not installed" >&2
  exit 1
fi
display=""
for n in $(seq 90 160); do
  if [ ! -e "/tmp/.X${n}-lock" ] && [ ! -e "/tmp/.X11-unix/X${n}" ]; then display=$n; break; fi
done
[ -n "$display" ] || { echo "with_xvfb.sh: no free display number" >&2; exit 1; }
Xvfb ":${display}" -screen 0 1600x1000x24 -nolisten tcp >/dev/null 2>&1 &
xvfb_pid=$!
config_dir=$(mktemp -d)
cleanup() { kill "$xvfb_pid" 2>/dev/null; wait "$xvfb_pid" 2>/dev/null; rm -rf "$config_dir"; }
trap cleanup EXIT
for _ in $(seq 1 100); do
  [ -e "/tmp/.X11-unix/X${display}" ] && break
  kill -0 "$xvfb_pid" 2>/dev/null || { echo "with_xvfb.sh: Xvfb :${display} failed to start" >&2; exit 1; }
  sleep 0.05
done
DISPLAY=":${display}" XDG_CONFIG_HOME="$config_dir" "$@"
