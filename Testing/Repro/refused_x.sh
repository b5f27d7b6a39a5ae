#!/bin/sh
# ctests psl.pv.launcher.refused_x.np2 and psl.pv.plugin.refused_x.np2: ParaView's first-render
# deadlock (docs/reliability.md, "The hang's cause") kept away. With rank 1's X display test
# refused (the LD_PRELOAD shim SHIM), a 2-rank pvbatch run, with --symmetric and with
# ParaView's default launch, must render within 60 s:
#   MODE launcher: ParaView alone (xdisplay_hang.py) through the tests' rank launcher
#     (Testing/Python/stagger.sh, which passes --disable-xdisplay-test);
#   MODE plugin: the tests' slice with our representation (refused_x_lic.py, PLUGIN loaded)
#     through a plain launcher without that option: the plugin's initializer
#     (vtkPSLPluginStartup) skips the test.
# Without either, the first render deadlocks (scripts/repro-paraview-hang). A lost X connection
# (this machine's X race, "bad X server connection") is run again, at most 5 times, and counted.
#   refused_x.sh MODE SHIM PVBATCH PLUGIN OUTDIR MPIEXEC [MPIEXEC ARGS...]
mode=$1 shim=$2 pvbatch=$3 plugin=$4 out=$5
shift 5
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
status=0
for launch in --symmetric default; do
  opt=$([ "$launch" = default ] || echo "$launch")
  races=0
  while :; do
    rm -f "$out/log.txt" "$out/render.ok" "$out/slice.ok"
    if [ "$mode" = launcher ]; then
      # shellcheck disable=SC2086
      setsid "$@" -x LD_PRELOAD="$shim" -x PSL_REFUSE_X_RANK=1 -np 2 \
        sh "$here/../Python/stagger.sh" "$pvbatch" $opt "$here/xdisplay_hang.py" "$out" \
        >"$out/log.txt" 2>&1 &
      ok="$out/render.ok"
    else
      # shellcheck disable=SC2086
      setsid "$@" -x LD_PRELOAD="$shim" -x PSL_REFUSE_X_RANK=1 -x HWLOC_COMPONENTS=-gl -np 2 \
        sh -c 'sleep "${OMPI_COMM_WORLD_RANK:-0}"; exec "$@"' sh "$pvbatch" $opt \
        "$here/refused_x_lic.py" "$plugin" "$out" slice >"$out/log.txt" 2>&1 &
      ok="$out/slice.ok"
    fi
    pid=$!
    waited=0
    while kill -0 "$pid" 2>/dev/null && [ "$waited" -lt 60 ]; do
      sleep 1
      waited=$((waited + 1))
    done
    if kill -0 "$pid" 2>/dev/null; then
      pkill -KILL -s "$pid" 2>/dev/null
      wait "$pid" 2>/dev/null
      echo "FAIL ($mode, $launch): still running after 60 s: the first render deadlocked"
      status=1
      break
    fi
    wait "$pid" 2>/dev/null
    if [ -f "$ok" ]; then
      echo "ok ($mode, $launch): rendered in ${waited} s with rank 1's X display test refused"
      break
    elif grep -q "bad X server connection" "$out/log.txt" && [ "$races" -lt 5 ]; then
      races=$((races + 1))
      echo "($mode, $launch): X race (a lost connection), run again"
      continue
    fi
    echo "FAIL ($mode, $launch): ended in ${waited} s without rendering; log:"
    tail -n 20 "$out/log.txt"
    status=1
    break
  done
  echo "refused_x ($mode, $launch): $races X-display race(s) retried"
done
exit $status
