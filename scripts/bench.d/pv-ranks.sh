#!/usr/bin/env bash
# ParaView at N ranks (issue 16, part 4): pvbatch on 1, 2, 4 and 8 ranks, ours ("Parallel Surface
# LIC", distributed surfaces) and ParaView 5.11's built-in "Surface LIC" at equal settings, on
# the teapot at Resolution 128 (1,048,576 triangles, its patches spread over the ranks), at
# 800x800 and 1920x1080. Every rank is single-threaded (LP_NUM_THREADS=1) and runs with
# psl_mpi_meter preloaded (CPU time inside MPI calls, bytes sent, IceT's own CPU time and
# ParaView's readback for IceT); the report models each frame as Table 2.1 does (the largest
# rank's CPU time outside MPI plus its bytes over 800 MB/s). The rank counts and both
# representations are interleaved in every repetition. With --base PLUGIN a second build's
# plugin runs too (ours at the top rank count), interleaved with this one: a before/after.
# Writes OUT/summary.json, OUT/table.md and OUT/pv_ranks.png (default out/bench-pv-ranks).
# About 15 minutes with the defaults.
#   scripts/bench pv-ranks [OUT] [--ranks "1 2 4 8"] [--frames F] [--reps R]
#                         [--sizes 800x800,1920x1080] [--base PLUGIN.so] [--only ours|builtin]
source "$(dirname "${BASH_SOURCE[0]}")/../_common.sh"
psl_install
psl_build
OUT=${1:-$PSL_ROOT/out/bench-pv-ranks}
[ $# -gt 0 ] && shift
RANKS="1 2 4 8"
FRAMES=8
REPS=3
SIZES=800x800,1920x1080
BASE=""
REPS_OF="ours builtin"
while [ $# -gt 0 ]; do
  case "$1" in
    --ranks) RANKS=$2; shift 2 ;;
    --frames) FRAMES=$2; shift 2 ;;
    --reps) REPS=$2; shift 2 ;;
    --sizes) SIZES=$2; shift 2 ;;
    --base) BASE=$2; shift 2 ;;
    --only) REPS_OF=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
[ -z "$BASE" ] || [ -f "$BASE" ] || { echo "--base: no plugin at $BASE" >&2; exit 2; }
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
rm -f "$OUT"/*_rank*.json "$OUT"/*.ok
PLUGIN="$PSL_BUILD/lib/paraview-5.11/plugins/ParallelSurfaceLIC/ParallelSurfaceLIC.so"
METER="$PSL_BUILD/lib/libpsl_mpi_meter.so"
[ -f "$METER" ] || psl_fail "no $METER (the build makes it when MPI is found)" /dev/null
TOP=$(echo $RANKS | tr ' ' '\n' | sort -n | tail -1)
PY="$PSL_ROOT/Testing/Python"

one() { # tag ranks representation plugin
  local tag=$1 np=$2 rep=$3 plugin=$4 ok="$OUT/$1_np$2_$3.ok"
  # a hang (ParaView's rare delivery hang) is killed and run again: a frame of the slowest
  # configuration takes about 3 s, so 10 + 2 x frames x 4 s per view size is ample
  PSL_ATTEMPT_TIMEOUT=$((60 + 2 * (FRAMES + 2) * 4 * 2)) sh "$PY/retry_x_race.sh" "$ok" \
    mpirun --allow-run-as-root --oversubscribe -x LP_NUM_THREADS=1 -x DISPLAY \
    -x LD_PRELOAD="$METER" -np "$np" sh "$PY/stagger.sh" \
    pvbatch --symmetric "$PSL_ROOT/Testing/Benchmarks/pv_rank_scaling.py" "$plugin" "$OUT" \
    --only "$rep" --frames "$FRAMES" --sizes "$SIZES" --tag "$tag" --ok "$ok" \
    >"$OUT/$tag.np$np.$rep.log" 2>&1 || { tail -n 30 "$OUT/$tag.np$np.$rep.log"; return 1; }
  grep -E "median wall frame|HANG|PV-ASSERT" "$OUT/$tag.np$np.$rep.log" | sed "s/^/$tag: /"
}

run_all() {
  for rep_i in $(seq "$REPS"); do
    for np in $RANKS; do
      for rep in $REPS_OF; do
        one "rep$rep_i" "$np" "$rep" "$PLUGIN" || return 1
      done
      if [ -n "$BASE" ] && [ "$np" = "$TOP" ]; then
        one "base-rep$rep_i" "$np" ours "$BASE" || return 1
      fi
    done
  done
}
psl_with_display run_all || exit 1
/usr/bin/python3 "$PSL_ROOT/Testing/Benchmarks/pv_ranks_report.py" "$OUT"
