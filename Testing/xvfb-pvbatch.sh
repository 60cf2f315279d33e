#!/usr/bin/env bash
# Runs pvbatch (Debian's renders through GLX) under a virtual X server: xvfb-run -a ARGS...
# Xvfb's own messages go to a log that is printed when the run fails. Once in a CI run
# (2026-12-21) pvbatch met "bad X server connection" although xvfb-run had started its Xvfb
# (the test ran alone): only that failure, before any of the script ran, is retried once, so a
# failing script still fails.
set -uo pipefail
log=$(mktemp)
out=$(mktemp)
trap 'rm -f "$log" "$out"' EXIT
for attempt in 1 2; do
  xvfb-run -a -e "$log" "$@" 2>&1 | tee "$out"
  status=${PIPESTATUS[0]}
  if [ "$status" -eq 0 ]; then
    exit 0
  fi
  echo "== xvfb-run exited with $status (attempt $attempt); Xvfb's log:" >&2
  cat "$log" >&2
  if ! grep -q "bad X server connection" "$out"; then
    exit "$status"
  fi
done
exit "$status"
