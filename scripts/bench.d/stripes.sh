#!/usr/bin/env bash
# The reference's Table 2.1: sort-first stripes on 1..8 MPI ranks, static / time-based /
# pixel-counting balancing, rotating teapot (36 frames, 10 degrees apart), 800x800, 128^3 field.
# Each rank single-threaded (LP_NUM_THREADS=1). The rank counts are interleaved and repeated
# (--reps, default 3) so that the machine's drift hits every rank count alike; the report takes
# medians over the repetitions. Results (JSON per run, summary.json, table.md, speedup.png) in
# out/bench-stripes (or the first argument).
# --base BUILD: a second build's psl_bench_stripes (BUILD/bin) runs too, interleaved with this
# one in every repetition (OUT/base, reported after this build's table): a before/after.
#   scripts/bench stripes [OUT] [--reps N] [--ranks "1 2 ... 8"] [--frames F] [--base BUILD]
source "$(dirname "${BASH_SOURCE[0]}")/../_common.sh"
psl_install
psl_build
OUT=${1:-$PSL_ROOT/out/bench-stripes}
[ $# -gt 0 ] && shift
REPS=3
RANKS="1 2 3 4 5 6 7 8"
FRAMES=36
BASE=""
while [ $# -gt 0 ]; do
  case "$1" in
    --reps) REPS=$2; shift 2 ;;
    --ranks) RANKS=$2; shift 2 ;;
    --frames) FRAMES=$2; shift 2 ;;
    --base) BASE=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
[ -z "$BASE" ] || [ -x "$BASE/bin/psl_bench_stripes" ] ||
  { echo "--base: no $BASE/bin/psl_bench_stripes" >&2; exit 2; }
# one repetition of every rank count with the binary $1 into the directory $2
run_build() {
  local bin=$1 dir=$2 np
  mkdir -p "$dir"
  for np in $RANKS; do
    LP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -x LP_NUM_THREADS -x DISPLAY \
      -np "$np" "$bin" --width 800 --height 800 --volume 128 \
      --frames "$FRAMES" --degrees 10 --json "$dir/np$np.json" \
      >"$dir/np$np.log" 2>&1 || { tail -n 30 "$dir/np$np.log"; return 1; }
  done
}
run_all() {
  for rep in $(seq 1 "$REPS"); do
    echo "repetition $rep/$REPS: ranks $RANKS"
    run_build "$PSL_BUILD/bin/psl_bench_stripes" "$OUT/rep$rep" || return 1
    if [ -n "$BASE" ]; then
      echo "repetition $rep/$REPS: ranks $RANKS, base build $BASE"
      run_build "$BASE/bin/psl_bench_stripes" "$OUT/base/rep$rep" || return 1
    fi
  done
}
psl_with_display run_all
/usr/bin/python3 "$PSL_ROOT/Testing/Benchmarks/stripes_report.py" "$OUT"
if [ -n "$BASE" ]; then
  echo "base build $BASE:"
  /usr/bin/python3 "$PSL_ROOT/Testing/Benchmarks/stripes_report.py" "$OUT/base"
fi
