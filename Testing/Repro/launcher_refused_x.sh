#!/bin/sh
# ctest psl.pv.launcher.refused_x.np2: the tests' rank launcher (Testing/Python/stagger.sh) keeps
# ParaView's first-render deadlock away (docs/reliability.md, "The hang's cause"). With rank 1's
# first X connection refused (the LD_PRELOAD shim SHIM), a 2-rank pvbatch run of
# xdisplay_hang.py through the launcher, with --symmetric and with ParaView's default launch,
# must end within 60 s with rank 1 alone stopped where its render window opens ("bad X server
# connection"). Without the launcher's --disable-xdisplay-test the refused connection is rank 1's
# X display test and the first render deadlocks (scripts/repro-paraview-hang). A lost connection
# of another rank (this machine's X race) is run again, at most 5 times, and counted.
#   launcher_refused_x.sh SHIM PVBATCH OUTDIR MPIEXEC [MPIEXEC ARGS...]
shim=$1 pvbatch=$2 out=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
status=0
for launch in --symmetric default; do
  races=0
  while :; do
    rm -f "$out/log.txt"
    # shellcheck disable=SC2046
    setsid "$@" -x LD_PRELOAD="$shim" -x PSL_REFUSE_X_RANK=1 -np 2 \
      sh "$here/../Python/stagger.sh" "$pvbatch" $([ "$launch" = default ] || echo "$launch") \
      "$here/xdisplay_hang.py" "$out" >"$out/log.txt" 2>&1 &
    pid=$!
    waited=0
    while kill -0 "$pid" 2>/dev/null && [ "$waited" -lt 60 ]; do
      sleep 1
      waited=$((waited + 1))
    done
    if kill -0 "$pid" 2>/dev/null; then
      pkill -KILL -s "$pid" 2>/dev/null
      wait "$pid" 2>/dev/null
      echo "FAIL ($launch): still running after 60 s: the first render deadlocked"
      status=1
      break
    fi
    wait "$pid" 2>/dev/null
    ranks=$(sed 's/\x1b\[[0-9;]*m//g' "$out/log.txt" | grep "bad X server connection" |
      grep -o "pvbatch\.[0-9]*" | sort -u | tr '\n' ' ')
    if [ "$ranks" = "pvbatch.1 " ]; then
      echo "ok ($launch): ended in ${waited} s, rank 1 stopped at its refused connection"
      break
    elif [ -n "$ranks" ] && [ "$races" -lt 5 ]; then
      races=$((races + 1))
      echo "($launch): X race (${ranks}lost a connection), run again"
      continue
    fi
    echo "FAIL ($launch): ended in ${waited} s without rank 1 alone stopping at its refused" \
      "connection (ranks reporting a lost connection: ${ranks:-none}); log:"
    tail -n 20 "$out/log.txt"
    status=1
    break
  done
  echo "launcher_refused_x ($launch): $races X-display race(s) retried"
done
exit $status
