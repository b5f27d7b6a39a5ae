#!/usr/bin/env bash
# Ours against ParaView 5.11's built-in Surface LIC at equal settings in one pvbatch rank (issue
# 16, part 1): RK4, 40 steps of 0.25 px each way, single pass, no contrast, on the tests' teapot
# and on the tests' Wavelet slice (800x800); single-threaded llvmpipe, the
# scenes and representations interleaved in each repetition, medians. Also ours with RK2, the default integrator, whose image error equals RK4's at this step
# (the comparison at equal image error). About 5 minutes.
# Writes OUT/summary.json, OUT/table.md and OUT/equal.png (default out/bench-equal).
#   scripts/bench equal [OUT] [--reps R] [--frames F]
source "$(dirname "${BASH_SOURCE[0]}")/../_common.sh"
psl_install
psl_build
OUT=${1:-$PSL_ROOT/out/bench-equal}
[ $# -gt 0 ] && shift
REPS=3
FRAMES=8
while [ $# -gt 0 ]; do
  case "$1" in
    --reps) REPS=$2; shift 2 ;;
    --frames) FRAMES=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
rm -f "$OUT"/rep*_*.json
PLUGIN="$PSL_BUILD/lib/paraview-5.11/plugins/ParallelSurfaceLIC/ParallelSurfaceLIC.so"
run_all() {
  for k in $(seq "$REPS"); do
    for scene in teapot slice; do
      # ours-rk2: our default integrator, whose image error equals RK4's at this step
      # (docs/error-report.md): the comparison at equal image error
      for rep in ours builtin ours-rk2; do
        LP_NUM_THREADS=1 pvbatch "$PSL_ROOT/Testing/Benchmarks/pv_equal_settings.py" "$PLUGIN" \
          "$OUT" --only ${rep%-rk2} --scene $scene --frames "$FRAMES" --tag "rep$k" \
          --label $rep $([ $rep = ours-rk2 ] && echo --integrator RK2) \
          >"$OUT/rep${k}_${scene}_$rep.log" 2>&1 || { tail -n 30 "$OUT/rep${k}_${scene}_$rep.log"; return 1; }
        grep median "$OUT/rep${k}_${scene}_$rep.log" | sed "s/^/rep$k: /"
      done
    done
  done
}
psl_with_display run_all || exit 1
/usr/bin/python3 "$PSL_ROOT/Testing/Benchmarks/equal_report.py" "$OUT"
