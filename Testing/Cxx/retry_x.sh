#!/bin/sh
# Runs a C++ GPU test command; if it fails only because a process could not open the X display
# ("bad X server connection": processes connecting to one Xvfb at the same moment as another
# test's sometimes lose that race on this machine), runs it again, at most 4 times in all. Any
# other failure is final, with the command's exit code. Prints every attempt's output.
#   retry_x.sh COMMAND ARGS...
for attempt in 1 2 3 4; do
  LOG=$(mktemp)
  "$@" >"$LOG" 2>&1
  rc=$?
  cat "$LOG"
  if [ "$rc" -eq 0 ] || ! grep -q "bad X server connection" "$LOG"; then
    rm -f "$LOG"
    exit "$rc"
  fi
  rm -f "$LOG"
  echo "retry_x.sh: attempt $attempt lost the X display race (bad X server connection); again"
  sleep 1
done
exit "$rc"
