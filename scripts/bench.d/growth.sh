#!/usr/bin/env bash
# Cost growth: the rotating teapot of Table 2.1 (128^3 field, RK4, pixel-counting stripes) with
#   - the viewport from 400x400 to 3840x2160, on 1 and 8 ranks;
#   - the camera zoomed from 0.5x to 2.8x at 800x800 (covered pixels from about 30k to all), on
#     1 and 8 ranks;
#   - 1 to 8 ranks at 800x800 and 1920x1080, modelled on to 64 ranks from the measured per-rank
#     costs (Testing/Benchmarks/growth_report.py states the model).
# Modelled frame times as in scripts/bench stripes (per-rank CPU times, LP_NUM_THREADS=1, bytes
# over 800 MB/s). Runs interleaved REPS times (default 1); medians. Writes OUT (default
# out/bench-growth): one JSON per run, summary.json, table.md, growth.png.
#   scripts/bench growth [OUT] [--frames F] [--reps R]
source "$(dirname "${BASH_SOURCE[0]}")/../_common.sh"
psl_install
psl_build
OUT=${1:-$PSL_ROOT/out/bench-growth}
[ $# -gt 0 ] && shift
FRAMES=8
REPS=1
while [ $# -gt 0 ]; do
  case "$1" in
    --frames) FRAMES=$2; shift 2 ;;
    --reps) REPS=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
# "ranks width height zoom" of every run (the three sweeps share some)
configs() {
  local np s z
  for np in 1 8; do
    for s in 400x400 800x800 1280x720 1920x1080 2560x1440 3840x2160; do
      echo "$np ${s%x*} ${s#*x} 1"
    done
    for z in 0.5 0.7 1.4 2 2.8; do echo "$np 800 800 $z"; done
  done
  for np in 2 3 4 5 6 7; do
    echo "$np 800 800 1"
    echo "$np 1920 1080 1"
  done
}
run_all() {
  local rep np w h z name
  for rep in $(seq 1 "$REPS"); do
    mkdir -p "$OUT/rep$rep"
    while read -r np w h z; do
      name="np${np}_${w}x${h}_z${z}"
      echo "repetition $rep/$REPS: $np rank(s), ${w}x${h}, zoom $z"
      LP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -x LP_NUM_THREADS -x DISPLAY \
        -np "$np" "$PSL_BUILD/bin/psl_bench_stripes" --width "$w" --height "$h" --volume 128 \
        --frames "$FRAMES" --warmup 2 --degrees 10 --modes pixel --zoom "$z" \
        --json "$OUT/rep$rep/$name.json" >"$OUT/rep$rep/$name.log" 2>&1 </dev/null ||
        { tail -n 30 "$OUT/rep$rep/$name.log"; return 1; }
    done < <(configs)
  done
}
psl_with_display run_all
/usr/bin/python3 "$PSL_ROOT/Testing/Benchmarks/growth_report.py" "$OUT"
