#!/usr/bin/env bash
# Two builds against each other on this machine, interleaved (a refactoring's "no change of
# performance" check): the single-rank frame time of the pass on the teapot of `scripts/bench
# builtin` (psl_bench, RK4, 40 steps, 800x800, 128^3 tornado), the reference's Table 2.1 at 1 and 8 ranks
# (psl_bench_stripes: static, time-based and pixel-counting stripes, 36 frames) and the bricking
# benchmark's replicated and bricked 128^3 fields at 8 ranks. Every repetition runs both builds
# one after the other, so the machine's drift hits both alike; the report takes medians over the
# repetitions. Results (JSON, table.md, plot) in out/bench-commits (or --out).
#   scripts/bench commits --base BUILD_A --new BUILD_B [--reps N] [--frames F] [--out DIR]
source "$(dirname "${BASH_SOURCE[0]}")/../_common.sh"
BASE=""
NEW="$PSL_BUILD"
REPS=2
FRAMES=36
OUT=$PSL_ROOT/out/bench-commits
while [ $# -gt 0 ]; do
  case "$1" in
    --base) BASE=$2; shift 2 ;;
    --new) NEW=$2; shift 2 ;;
    --reps) REPS=$2; shift 2 ;;
    --frames) FRAMES=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x "$BASE/bin/psl_bench" ] && [ -x "$NEW/bin/psl_bench" ] || {
  echo "need --base and --new build folders with bin/psl_bench" >&2
  exit 2
}
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
export LP_NUM_THREADS=1
export MALLOC_MMAP_THRESHOLD_=${MALLOC_MMAP_THRESHOLD_:-33554432}
export MALLOC_TRIM_THRESHOLD_=${MALLOC_TRIM_THRESHOLD_:-67108864}
MPI=(mpirun --allow-run-as-root --oversubscribe -x LP_NUM_THREADS -x DISPLAY
  -x MALLOC_MMAP_THRESHOLD_ -x MALLOC_TRIM_THRESHOLD_)
run() { # name log command...
  local log=$1
  shift
  "$@" >"$log" 2>&1 || { tail -n 30 "$log"; return 1; }
}
run_all() {
  for rep in $(seq 1 "$REPS"); do
    for which in base new; do
      local build=$BASE
      [ "$which" = new ] && build=$NEW
      local d="$OUT/$which/rep$rep"
      mkdir -p "$d" "$OUT/$which/bricks"
      echo "repetition $rep/$REPS: $which ($build)"
      run "$d/single.log" "$build/bin/psl_bench" --scene teapot-points --width 800 --height 800 \
        --volume 128 --steps 40 --step-size 0.25 --frames 5 --warmup 1 --json "$d/single.json"
      for np in 1 8; do
        run "$d/np$np.log" "${MPI[@]}" -np "$np" "$build/bin/psl_bench_stripes" --width 800 \
          --height 800 --volume 128 --frames "$FRAMES" --degrees 10 --json "$d/np$np.json"
      done
      for cfg in replicated bricked; do
        local flag=""
        [ "$cfg" = bricked ] && flag="--bricked --bricks-per-rank 1"
        run "$OUT/$which/bricks/${cfg}_128_rep$rep.log" "${MPI[@]}" -np 8 \
          "$build/bin/psl_bench_stripes" --width 800 --height 800 --volume 128 \
          --frames "$FRAMES" --modes time,pixel $flag \
          --json "$OUT/$which/bricks/${cfg}_128_rep$rep.json"
      done
    done
  done
}
psl_with_display run_all
for which in base new; do
  /usr/bin/python3 "$PSL_ROOT/Testing/Benchmarks/stripes_report.py" "$OUT/$which" >/dev/null
  /usr/bin/python3 "$PSL_ROOT/Testing/Benchmarks/bricks_report.py" "$OUT/$which/bricks" >/dev/null
done
/usr/bin/python3 "$PSL_ROOT/Testing/Benchmarks/commits_report.py" "$OUT"
