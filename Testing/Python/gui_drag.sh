#!/bin/sh
# GUI test of a camera drag with the progressive LIC, client/server, under the caller's X display:
#   gui_drag.sh MPIEXEC PVSERVER PARAVIEW PLUGIN TESTDIR OUTDIR
# Twice the same drag: pvserver on 2 ranks (mpirun) on a free loopback port, the paraview client
# connects (--url) and TestGUIDrag.py shows a tilted plane with InteractiveLIC "Plain surface"
# (run 1, the reference: ParaView's LOD geometry without LIC) and then "Progressive" (run 2);
# openbox manages the window, xdotool drags the camera across the render view (mouse button 1,
# the same moves both times, so the same cameras) and xwd dumps the screen after each move and
# after the drag; gui_drag_check.py compares each progressive dump's surface with the plain
# one's of the same move: a stale stripe (rows of an older camera) would put the silhouette
# elsewhere in its rows.
set -u
MPIEXEC=$1 PVSERVER=$2 PARAVIEW=$3 PLUGIN=$4 TESTDIR=$5 OUT=$6
rm -rf "$OUT"
mkdir -p "$OUT/config/ParaView"
printf '[General]\nGeneralSettings.ShowWelcomeDialog=0\n' >"$OUT/config/ParaView/ParaView5.11.0.ini"
export XDG_CONFIG_HOME="$OUT/config" PSL_PLUGIN="$PLUGIN" PSL_TEST_DIR="$TESTDIR"
openbox >"$OUT/openbox.log" 2>&1 &
wm=$!
fail=0
drag() { # name, InteractiveLIC mode
  PORT=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  "$MPIEXEC" --allow-run-as-root --oversubscribe -x DISPLAY -np 2 "$PVSERVER" \
    --server-port="$PORT" >"$OUT/$1.server.log" 2>&1 &
  server=$!
  sleep 2
  rm -f "$OUT/scene.ready"
  PSL_GUI_INTERACTIVE="$2" PSL_MARKER="$OUT/scene.ready" timeout 240 "$PARAVIEW" \
    --url="cs://127.0.0.1:$PORT" --script="$TESTDIR/TestGUIDrag.py" >"$OUT/$1.client.log" 2>&1 &
  pv=$!
  for _ in $(seq 240); do [ -f "$OUT/scene.ready" ] && break; sleep 0.5; done
  sleep 4
  win=$(xdotool search --onlyvisible --name "ParaView 5" | head -n 1)
  if [ -z "$win" ] || [ ! -f "$OUT/scene.ready" ]; then
    echo "FAIL: $1: the ParaView window or its scene did not come up"; fail=1
  else
    xdotool windowmove "$win" 0 0 windowsize "$win" 1920 1080
    sleep 3
    xdotool mousemove 1200 560 mousedown 1
    n=0
    for x in 1220 1240 1260 1280 1300 1320 1340 1360; do
      xdotool mousemove "$x" 560
      sleep 1
      n=$((n + 1))
      xwd -root -silent >"$OUT/$1_$n.xwd"
    done
    xdotool mouseup 1
    sleep 3
    xwd -root -silent >"$OUT/$1_after.xwd"
  fi
  kill "$pv" 2>/dev/null
  wait "$pv" 2>/dev/null
  sleep 2
  kill "$server" 2>/dev/null
  wait "$server" 2>/dev/null
}
drag plain "Plain surface"
drag progressive "Progressive"
kill "$wm" 2>/dev/null
if [ $fail -eq 0 ]; then
  /usr/bin/python3 "$TESTDIR/gui_drag_check.py" "$OUT" || fail=1
  grep -q "progressive LIC" "$OUT/progressive.server.log" &&
    echo "server log: progressive interactive frames" ||
    { echo "FAIL: the server log shows no progressive interactive frame"; fail=1; }
fi
[ $fail -eq 0 ] && echo "RESULT: PASS" || echo "RESULT: FAIL"
exit $fail
