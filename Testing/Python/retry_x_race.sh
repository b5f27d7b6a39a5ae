#!/bin/sh
# Runs a ParaView test command; if it fails only because a process could not open the X display
# ("bad X server connection": several ranks connecting to one Xvfb at the same moment sometimes
# lose that race on this machine), runs it again, at most 8 times in all. Any other failure is
# final. The verdict is the file OK (written by the test script).
#   retry_x_race.sh OK COMMAND ARGS...
OK=$1
shift
for attempt in 1 2 3 4 5 6 7 8; do
  rm -f "$OK"
  LOG=$(mktemp)
  "$@" >"$LOG" 2>&1
  cat "$LOG"
  if [ -f "$OK" ]; then
    rm -f "$LOG"
    exit 0
  fi
  if ! grep -q "bad X server connection" "$LOG"; then
    rm -f "$LOG"
    exit 1
  fi
  rm -f "$LOG"
  echo "retry_x_race: attempt $attempt lost the X display race; running again"
  sleep $((2 + attempt % 3))
done
exit 1
