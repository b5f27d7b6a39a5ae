#!/usr/bin/env bash
# Bricking benchmark (first measurements for the bricking issue): the rotating teapot on 8 MPI
# ranks, replicated 128^3 field against bricked 128^3 and 512^3 fields (each rank generates only
# its own brick). Modelled frame time as in scripts/bench stripes, plus the bricks' exchange
# (the largest per-rank bytes sent over 800 MB/s); per-rank vector-field memory and peak RSS.
# Configurations: replicated 128^3, bricked 128^3 (one brick a rank), bricked 128^3 with two
# bricks a rank (more bricks than ranks), bricked 512^3; run interleaved REPS times (default 3),
# the report gives medians over the repetitions.
# --with-768: also bricked 768^3 (5.4 GB of field, 680 MB a rank at 8 ranks; its last frame is
# not checked against one rank, which would need the whole field on the root).
#   scripts/bench bricks [OUT] [--frames F] [--ranks N] [--reps R] [--with-768]
source "$(dirname "${BASH_SOURCE[0]}")/../_common.sh"
psl_install
psl_build
OUT=${1:-$PSL_ROOT/out/bench-bricks}
[ $# -gt 0 ] && shift
FRAMES=36
NP=8
REPS=3
BIG=""
while [ $# -gt 0 ]; do
  case "$1" in
    --frames) FRAMES=$2; shift 2 ;;
    --ranks) NP=$2; shift 2 ;;
    --reps) REPS=$2; shift 2 ;;
    --with-768) BIG="bricked 768 1"; shift ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
# The same glibc allocator state for every configuration: the thresholds that glibc's own dynamic
# adjustment reaches once a process has freed a block of 32 MiB (its maximum). A 128^3 run gets
# there by itself (it frees 25 MB field copies while it sets up); a 512^3 run frees only blocks
# above that maximum, which leave the thresholds at their 128 KiB start, so glibc returns
# llvmpipe's per-frame binning memory to the kernel and page-faults it back in every frame
# (measured: +4-5 ms a frame per rank). Override by exporting them before the call.
export MALLOC_MMAP_THRESHOLD_=${MALLOC_MMAP_THRESHOLD_:-33554432}
export MALLOC_TRIM_THRESHOLD_=${MALLOC_TRIM_THRESHOLD_:-67108864}
run_all() {
  rm -f "$OUT"/*.json
  for rep in $(seq 1 "$REPS"); do
    for cfg in "replicated 128 1" "bricked 128 1" "bricked 128 2" "bricked 512 1" ${BIG:+"$BIG"}; do
      set -- $cfg
      flag=""
      name="$1_$2"
      [ "$1" = bricked ] && flag="--bricked --bricks-per-rank $3"
      [ "$3" != 1 ] && name="${name}_k$3"
      [ "$2" -gt 512 ] && flag="$flag --seam-check 0"
      echo "repetition $rep: $NP ranks, $1 $2^3, $3 brick(s) a rank"
      LP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -x LP_NUM_THREADS -x DISPLAY \
        -x MALLOC_MMAP_THRESHOLD_ -x MALLOC_TRIM_THRESHOLD_ \
        -np "$NP" "$PSL_BUILD/bin/psl_bench_stripes" --width 800 --height 800 --volume "$2" \
        --frames "$FRAMES" --modes time,pixel $flag --json "$OUT/${name}_rep$rep.json" \
        >"$OUT/${name}_rep$rep.log" 2>&1 || { tail -n 30 "$OUT/${name}_rep$rep.log"; return 1; }
    done
  done
}
psl_with_display run_all
/usr/bin/python3 "$PSL_ROOT/Testing/Benchmarks/bricks_report.py" "$OUT"
