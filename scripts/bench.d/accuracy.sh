#!/usr/bin/env bash
# The error-against-run-time report: integration error of Euler / RK2 / RK4 against the exact flow
# maps of analytic fields and image error against a converged CPU reference, both against the LIC
# stage's run time; decomposition error against the buffer-zone scale; balance efficiency and
# overhead against the pixel-count down-sampling factor and the time-based damping (8 MPI ranks);
# stripe compression's bytes and codec time against raw. Each rank single-threaded
# (LP_NUM_THREADS=1). About 10 minutes; the balancing runs are repeated --reps times (default 3). Results in out/report-accuracy (or the first argument):
# accuracy.json and balance/*.json (raw), summary.json, table.md, *.png; prints the tables.
#   scripts/bench accuracy [OUT] [--ranks N] [--frames F] [--reps R] [--parts accuracy,balance]
# (--parts balance re-runs only the MPI runs and keeps OUT/accuracy.json)
source "$(dirname "${BASH_SOURCE[0]}")/../_common.sh"
psl_install
psl_build
OUT=${1:-$PSL_ROOT/out/report-accuracy}
[ $# -gt 0 ] && shift
RANKS=8
FRAMES=36
REPS=3
PARTS=accuracy,balance
while [ $# -gt 0 ]; do
  case "$1" in
    --parts) PARTS=$2; shift 2 ;;
    --ranks) RANKS=$2; shift 2 ;;
    --frames) FRAMES=$2; shift 2 ;;
    --reps) REPS=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$OUT/balance"
OUT=$(cd "$OUT" && pwd)
bench() { # repetition, name, then psl_bench_stripes options
  local rep=$1 name=$2
  shift 2
  echo "balancing, repetition $rep: $name"
  mkdir -p "$OUT/balance/rep$rep"
  LP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -x LP_NUM_THREADS -x DISPLAY \
    -np "$RANKS" "$PSL_BUILD/bin/psl_bench_stripes" --width 800 --height 800 --volume 128 \
    --frames "$FRAMES" --degrees 10 --json "$OUT/balance/rep$rep/$name.json" "$@" \
    >"$OUT/balance/rep$rep/$name.log" 2>&1 || { tail -n 30 "$OUT/balance/rep$rep/$name.log"; return 1; }
}
run_all() {
  if [[ $PARTS == *accuracy* ]]; then
    echo "accuracy: integration, scene, decomposition"
    LP_NUM_THREADS=1 "$PSL_BUILD/bin/psl_accuracy_report" --reps "$REPS" \
      --json "$OUT/accuracy.json" >"$OUT/accuracy.log" 2>&1 ||
      { tail -n 30 "$OUT/accuracy.log"; return 1; }
  fi
  [[ $PARTS == *balance* ]] || return 0
  rm -rf "$OUT/balance"
  # the balancing runs interleaved and repeated (the report takes medians over repetitions)
  for rep in $(seq 1 "$REPS"); do
    for f in 2 3 4 5 6 8 10; do
      bench "$rep" "pixel_f$f" --modes pixel --count-factor "$f"
    done
    # time-based balancing from static stripes (no warm-up): the damping shows in the convergence
    for d in 0.05 0.25 0.5 0.75 1.0; do
      bench "$rep" "time_d$d" --modes time --time-rate "$d" --warmup 0
    done
    bench "$rep" "pixel_raw" --modes pixel --compress 0
  done
}
psl_with_display run_all
/usr/bin/python3 "$PSL_ROOT/Testing/Benchmarks/accuracy_report.py" "$OUT"
