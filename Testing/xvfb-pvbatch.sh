#!/usr/bin/env bash
# Runs pvbatch (Debian's renders through GLX) under a virtual X server: xvfb-run -a ARGS...
# Xvfb's own messages go to a log that is printed when the run fails. In two CI runs
# (2026-12-21, 2026-12-22) pvbatch met "bad X server connection" on DISPLAY :99 although xvfb-run
# had started its Xvfb and the test ran alone (RUN_SERIAL), the second time on the retry too:
# only that failure, before any of the script ran, is retried, after a pause and from another
# server number each time, so a failing script still fails.
set -uo pipefail
log=$(mktemp)
out=$(mktemp)
trap 'rm -f "$log" "$out"' EXIT
status=1
for attempt in 1 2 3; do
  xvfb-run -a -n $((49 + 50 * attempt)) -e "$log" "$@" 2>&1 | tee "$out"
  status=${PIPESTATUS[0]}
  if [ "$status" -eq 0 ]; then
    exit 0
  fi
  echo "== xvfb-run exited with $status (attempt $attempt); Xvfb's log:" >&2
  cat "$log" >&2
  if ! grep -q "bad X server connection" "$out"; then
    exit "$status"
  fi
  ls -la /tmp/.X11-unix/ >&2 2>/dev/null || true
  sleep 3
done
exit "$status"
