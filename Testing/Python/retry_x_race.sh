#!/bin/sh
# Runs a ParaView test command; if it fails only because a process could not open the X display
# ("bad X server connection": several ranks connecting to one Xvfb at the same moment sometimes
# lose that race on this machine), runs it again, at most 8 times in all. Any other failure is
# final, except ParaView's vtkPVRenderView::Render assertion (the ranks disagree about
# distributed rendering; seen once in a fresh-clone run), which is reported as "PV-ASSERT" and
# run again. The verdict is the file OK (written by the test script).
# An attempt that runs longer than PSL_ATTEMPT_TIMEOUT seconds (default 60; a run takes at most
# about 20) is a hang: its processes, their states and kernel wait channels are printed, they are
# killed, and the command is run again; every hang is reported in the log as "HANG", with the
# last collectives each rank entered (PSL_TRACE_DIR, written by the compositer). The last line of
# every test's output counts the retries of each kind, passing or not.
#   retry_x_race.sh OK COMMAND ARGS...
OK=$1
shift
LIMIT=${PSL_ATTEMPT_TIMEOUT:-60}
TAG=$(basename "${OK%.ok}")
# every retry is counted and the counts printed last, so a passing test's log shows them too
XRACES=0
HANGS=0
ASSERTS=0
trap 'echo "retry_x_race: $XRACES X-display race(s), $HANGS hang(s), $ASSERTS ParaView assertion(s) retried"' EXIT
for attempt in 1 2 3 4 5 6 7 8; do
  rm -f "$OK"
  LOG=$(mktemp)
  # each rank's trace of the compositer's collectives (vtkPSLStripeCompositer::Trace)
  PSL_TRACE_DIR=$(mktemp -d)
  export PSL_TRACE_DIR
  setsid "$@" >"$LOG" 2>&1 &
  pid=$!
  waited=0
  while kill -0 "$pid" 2>/dev/null && [ "$waited" -lt "$LIMIT" ]; do
    sleep 1
    waited=$((waited + 1))
  done
  if kill -0 "$pid" 2>/dev/null; then
    echo "HANG: attempt $attempt still running after $LIMIT s; its processes:"
    for p in $(pgrep -f "$TAG"); do
      [ "$p" = "$$" ] && continue
      echo "== pid $p: $(tr '\0' ' ' </proc/$p/cmdline 2>/dev/null | cut -c1-160)"
      echo "   state $(awk '{print $3}' /proc/$p/stat 2>/dev/null), waiting in $(cat /proc/$p/wchan 2>/dev/null)"
    done
    for f in "$PSL_TRACE_DIR"/rank*.log; do
      [ -f "$f" ] && echo "== $(basename "$f" .log), last collectives: $(tail -n 3 "$f" | tr '\n' ';')"
    done
    /bin/kill -TERM -- "-$pid" 2>/dev/null
    sleep 2
    /bin/kill -KILL -- "-$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    cat "$LOG"
    rm -rf "$LOG" "$PSL_TRACE_DIR"
    echo "retry_x_race: attempt $attempt hung; running again"
    HANGS=$((HANGS + 1))
    continue
  fi
  wait "$pid"
  cat "$LOG"
  rm -rf "$PSL_TRACE_DIR"
  if [ -f "$OK" ]; then
    rm -f "$LOG"
    exit 0
  fi
  # ParaView's own disagreement between the ranks about distributed rendering, before our pass
  # draws (the same family as the rare delivery hang): reported as PV-ASSERT and run again
  if grep -q "vtkPVRenderView::Render(bool, bool): Assertion" "$LOG"; then
    rm -f "$LOG"
    echo "PV-ASSERT: attempt $attempt: ParaView's vtkPVRenderView::Render assertion (the ranks"
    echo "disagree about distributed rendering); running again"
    ASSERTS=$((ASSERTS + 1))
    continue
  fi
  if ! grep -q "bad X server connection" "$LOG"; then
    rm -f "$LOG"
    exit 1
  fi
  rm -f "$LOG"
  echo "retry_x_race: attempt $attempt lost the X display race; running again"
  XRACES=$((XRACES + 1))
  sleep $((2 + attempt % 3))
done
exit 1
