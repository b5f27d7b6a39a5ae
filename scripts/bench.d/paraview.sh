#!/usr/bin/env bash
# Ours against ParaView 5.11's built-in "Surface LIC", inside pvbatch at 1 and 2 ranks (the
# ParaView integration issue's comparison): frame times and each one's difference from its own
# 1-rank image. LP_NUM_THREADS=1: every rank single-threaded. About 2 minutes.
#   scripts/bench paraview [OUT] [--frames F] [--rounds R]
source "$(dirname "${BASH_SOURCE[0]}")/../_common.sh"
psl_install
psl_build
OUT=${1:-$PSL_ROOT/out/bench-paraview}
[ $# -gt 0 ] && shift
FRAMES=36
ROUNDS=1
while [ $# -gt 0 ]; do
  case "$1" in
    --frames) FRAMES=$2; shift 2 ;;
    --rounds) ROUNDS=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
PLUGIN="$PSL_BUILD/lib/paraview-5.11/plugins/ParallelSurfaceLIC/ParallelSurfaceLIC.so"
run_all() {
  rm -f "$OUT"/*.json
  for np in 1 2; do
    for rep in ours ours_replicated builtin; do
      [ "$rep" = ours_replicated ] && [ "$np" = 1 ] && continue
      args="--only ${rep%_replicated}"
      [ "$rep" = ours_replicated ] && args="--only ours --delivery Replicated"
      # (a rank that loses the race for the X display aborts: run again, 5 times at most)
      for attempt in 1 2 3 4 5; do
        LP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -x LP_NUM_THREADS -x DISPLAY \
          -np "$np" pvbatch --symmetric "$PSL_ROOT/Testing/Benchmarks/pv_compare_builtin.py" \
          "$PLUGIN" "$OUT" $args --frames "$FRAMES" --rounds "$ROUNDS" \
          >"$OUT/np${np}_$rep.log" 2>&1 && break
        grep -q "bad X server connection" "$OUT/np${np}_$rep.log" && [ $attempt -lt 5 ] ||
          { tail -n 30 "$OUT/np${np}_$rep.log"; return 1; }
        sleep 2
      done
      grep "median" "$OUT/np${np}_$rep.log"
    done
  done
}
psl_with_display run_all
/usr/bin/python3 "$PSL_ROOT/Testing/Benchmarks/pv_compare_report.py" "$OUT"
