#!/bin/sh
# Runs the in situ simulation, then its check (the tests of Testing/InSitu/insitu.cmake):
#   psl_insitu_run.sh OUT SIMULATION-COMMAND... -- CHECK-COMMAND...
# OUT is emptied first; the simulation's output (every rank's) goes to OUT/sim.log and to stdout
# (retry_x_race.sh looks there for a lost X-display race), its exit code to OUT/sim.rc. The
# check runs whatever the simulation did, and writes OUT.ok only if it holds.
OUT=$1
shift
rm -rf "$OUT" "$OUT.ok"
mkdir -p "$OUT"
SIM=""
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  SIM="$SIM '$(printf %s "$1" | sed "s/'/'\\\\''/g")'"
  shift
done
[ "$1" = "--" ] && shift
eval "$SIM" >"$OUT/sim.log" 2>&1
echo $? >"$OUT/sim.rc"
cat "$OUT/sim.log"
echo "psl_insitu_run: the simulation exited with $(cat "$OUT/sim.rc")"
exec "$@"
