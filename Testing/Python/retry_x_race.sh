#!/bin/sh
# Runs a ParaView test command; if it fails only because a process could not open the X display
# ("bad X server connection": several ranks connecting to one Xvfb at the same moment sometimes
# lose that race on this machine), runs it again, at most 8 times in all. That is the only retry.
# Any other failure is final: ParaView's vtkPVRenderView::Render assertion (the ranks disagree
# about distributed rendering) is reported as "PV-ASSERT", and an attempt that runs longer than
# PSL_ATTEMPT_TIMEOUT seconds (default 60; a run takes at most about 20) is a hang, reported as
# "FAIL: ... (a hang)" with its processes, their states and kernel wait channels and the last collectives each
# rank entered (PSL_TRACE_DIR: psl_pv_scene.start() logs the compositer's collectives there through
# vtkLogger); its processes are killed and the test
# fails. The verdict is the file OK (written by the test script). The last line of every test's
# output counts the X-display retries, hangs and assertions.
#   retry_x_race.sh OK COMMAND ARGS...
OK=$1
shift
LIMIT=${PSL_ATTEMPT_TIMEOUT:-60}
TAG=$(basename "${OK%.ok}")
# every retry is counted and the counts printed last, so a passing test's log shows them too
XRACES=0
HANGS=0
ASSERTS=0
trap 'echo "retry_x_race: $XRACES X-display race(s) retried, $HANGS hang(s), $ASSERTS ParaView assertion(s)"' EXIT
for attempt in 1 2 3 4 5 6 7 8; do
  rm -f "$OK"
  LOG=$(mktemp)
  # each rank's log of the compositer's collectives (vtkLogger, set up by psl_pv_scene.start())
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
    echo "FAIL: attempt $attempt still running after $LIMIT s (a hang); its processes:"
    for p in $(pgrep -f "$TAG"); do
      [ "$p" = "$$" ] && continue
      echo "== pid $p: $(tr '\0' ' ' </proc/$p/cmdline 2>/dev/null | cut -c1-160)"
      echo "   state $(awk '{print $3}' /proc/$p/stat 2>/dev/null), waiting in $(cat /proc/$p/wchan 2>/dev/null)"
    done
    for f in "$PSL_TRACE_DIR"/rank*.log; do
      [ -f "$f" ] && echo "== $(basename "$f" .log), last collectives: $(grep -E '\| (frame|Render)' "$f" | tail -n 3 | tr '\n' ';')"
    done
    /bin/kill -TERM -- "-$pid" 2>/dev/null
    sleep 2
    /bin/kill -KILL -- "-$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    cat "$LOG"
    rm -rf "$LOG" "$PSL_TRACE_DIR"
    echo "retry_x_race: attempt $attempt hung: the test fails (a hang is never retried)"
    HANGS=$((HANGS + 1))
    exit 1
  fi
  wait "$pid"
  cat "$LOG"
  rm -rf "$PSL_TRACE_DIR"
  if [ -f "$OK" ]; then
    rm -f "$LOG"
    exit 0
  fi
  # ParaView's own disagreement between the ranks about distributed rendering, before our pass
  # draws (one rank's X display test lost its connection: docs/reliability.md): reported as
  # PV-ASSERT, and the test fails (never retried)
  if grep -q "vtkPVRenderView::Render(bool, bool): Assertion" "$LOG"; then
    rm -f "$LOG"
    echo "PV-ASSERT: attempt $attempt: ParaView's vtkPVRenderView::Render assertion (the ranks"
    echo "disagree about distributed rendering): the test fails (not retried)"
    ASSERTS=$((ASSERTS + 1))
    exit 1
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
