#!/bin/bash
# Runs ParaView's Python miniapp (paraview.demos.wavelet_miniapp) with a Catalyst script, then
# checks its extracts and log (miniapp_check.py); the tests psl.pv.catalyst.miniapp.* (through
# Testing/Python/retry_x_race.sh, which repeats a run that lost the race for the X display).
#   miniapp_run.sh OUTDIR PVPYTHON MINIAPP_COMMAND... -- CHECK_ARGS...
# The miniapp's output (every rank's stdout and stderr) goes to OUTDIR/miniapp.log and is printed,
# its exit status to OUTDIR/miniapp.rc; PSL_OUTPUT_DIR=OUTDIR tells the Catalyst script where to
# write its PNGs. The verdict is OUTDIR/miniapp.ok (written by the checker).
OUT=$1
PVPYTHON=$2
shift 2
CMD=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  CMD+=("$1")
  shift
done
[ "$1" = "--" ] && shift
HERE=$(cd "$(dirname "$0")" && pwd)
rm -rf "$OUT"
mkdir -p "$OUT"
export PSL_OUTPUT_DIR="$OUT"
start=$(date +%s)
"${CMD[@]}" >"$OUT/miniapp.log" 2>&1
rc=$?
echo "$rc" >"$OUT/miniapp.rc"
cat "$OUT/miniapp.log"
echo "miniapp_run: the miniapp exited $rc after $(($(date +%s) - start)) s"
if grep -q "bad X server connection" "$OUT/miniapp.log"; then
  # (retry_x_race.sh sees the message above and runs the test again)
  exit 1
fi
"$PVPYTHON" "$HERE/miniapp_check.py" "$OUT" "$@"
