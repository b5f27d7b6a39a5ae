#!/bin/sh
# Client/server test driver: mpirun -np 3 pvserver on a free loopback port, the pvpython client
# (TestClientServerLIC.py), then the server must exit by itself once the client disconnects.
#   run_client_server.sh MPIEXEC PVSERVER PVPYTHON PLUGIN OUT.png BASELINE.png
set -u
MPIEXEC=$1 PVSERVER=$2 PVPYTHON=$3 PLUGIN=$4 OUT=$5 BASELINE=$6
HERE=$(cd "$(dirname "$0")" && pwd)
# the same client in a builtin session (no server): the reference of the 3-rank image
BUILTIN=${OUT%.png}_builtin.png
rm -f "$BUILTIN.ok"
"$PVPYTHON" --force-offscreen-rendering "$HERE/TestClientServerLIC.py" "$PLUGIN" builtin \
  "$BUILTIN" "$BASELINE" >"$BUILTIN.log" 2>&1
if [ ! -f "$BUILTIN.ok" ]; then
  echo "FAIL: the builtin session's run failed"; cat "$BUILTIN.log"; exit 1
fi
attempt=1
while :; do
PORT=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
rm -f "$OUT.ok"
"$MPIEXEC" --allow-run-as-root --oversubscribe -x DISPLAY -np 3 "$PVSERVER" \
  --server-port="$PORT" >"$OUT.server.log" 2>&1 &
SERVER=$!
"$PVPYTHON" --force-offscreen-rendering "$HERE/TestClientServerLIC.py" "$PLUGIN" "$PORT" "$OUT" \
  "$BASELINE" "$BUILTIN" >"$OUT.client.log" 2>&1
CLIENT=$?
cat "$OUT.client.log"
# the server exits when the client disconnects
i=0
while kill -0 "$SERVER" 2>/dev/null && [ $i -lt 60 ]; do sleep 1; i=$((i + 1)); done
if kill -0 "$SERVER" 2>/dev/null; then
  echo "FAIL: pvserver still running 60 s after the client disconnected"
  kill "$SERVER"; sleep 2; kill -9 "$SERVER" 2>/dev/null
  tail -n 20 "$OUT.server.log"
  exit 1
fi
wait "$SERVER"; RC=$?
echo "pvserver exited with $RC"
# a server rank lost the race for the X display (it aborted, or ParaView fell back to client
# rendering): not the plugin's failure; run again, at most 5 times in all
if { grep -q REMOTE_RENDERING_UNAVAILABLE "$OUT.client.log" ||
  grep -q "bad X server connection" "$OUT.server.log"; } && [ $attempt -lt 5 ]; then
  echo "run_client_server: attempt $attempt: the server could not render; running again"
  attempt=$((attempt + 1))
  sleep 2
  continue
fi
break
done
# the server root rendered in parallel, the surface distributed over its 3 ranks
PLAN=0
grep -q "sort-first: on (rank 0 of 3" "$OUT.server.log" &&
  grep -q "distributed surfaces" "$OUT.server.log" && PLAN=1
[ $PLAN -eq 1 ] && echo "server log: parallel frames with distributed surfaces" ||
  echo "FAIL: the server log shows no parallel frame with distributed surfaces"
[ "$CLIENT" -eq 0 ] && [ "$RC" -eq 0 ] && [ -f "$OUT.ok" ] && [ $PLAN -eq 1 ]
