#!/usr/bin/env bash
# Ranks on separate (simulated) hosts: one network namespace per MPI rank, veth pairs on a bridge,
# every link shaped with tbf (scripts/_hosts.sh), Open MPI over TCP between the namespaces. Per
# shaped link (default 1 and 10 Gbit/s):
#   - the MPI seam tests (teapot, slice), the fault test and the bricked test at N ranks;
#   - the Table 2.1 benchmark (psl_bench_stripes, rotating teapot, 800x800, 128^3, three
#     balancing modes, F frames each) at N ranks with --link-replay: after every frame the ranks
#     send the root that frame's stripe bytes again, timed alone (Testing/Benchmarks/LinkReplay.h),
#     against the model's bytes / link rate; the root link's byte counter checks the traffic.
# --table-ranks "2 3 ... 8": also the benchmark at those rank counts over the first link, for the
# Table 2.1 column with the measured link in place of the assumed one. One local one-rank run is
# the speedups' baseline (--table-frames: frames a mode there, default F; above 4 ranks every
# collective of a frame waits for busy-polling ranks on the 2 shared cores, a frame takes seconds
# of wall-clock time, and the CPU-time model does not see it). A rerun keeps the other links' and
# rank counts' results in OUT. Everything is torn down afterwards, also on failure or Ctrl-C. Needs
# root (ip netns, tc, real-time priority for the replay).
#   scripts/bench hosts [OUT] [--ranks N] [--frames F] [--links "1 10"] [--table-ranks "LIST"]
#                      [--table-frames F] [--check]
# OUT (default out/bench-hosts) gets summary.json, table.md, transfer.png and the runs' logs.
# --check: exit 1 unless every test passed and every link's measured transfer is within 25% of
# the model (the ctest entry psl.hosts.np4 runs it so, short).
source "$(dirname "${BASH_SOURCE[0]}")/../_common.sh"
source "$(dirname "${BASH_SOURCE[0]}")/../_hosts.sh"
if [ "${PSL_SKIP_BUILD:-0}" != 1 ]; then
  psl_install
  psl_build
fi
OUT=${1:-$PSL_ROOT/out/bench-hosts}
[ $# -gt 0 ] && shift
NP=4
FRAMES=36
LINKS="1 10"
TABLE_RANKS=""
TABLE_FRAMES=""
CHECK=0
while [ $# -gt 0 ]; do
  case "$1" in
    --ranks) NP=$2; shift 2 ;;
    --frames) FRAMES=$2; shift 2 ;;
    --links) LINKS=$2; shift 2 ;;
    --table-ranks) TABLE_RANKS=$2; shift 2 ;;
    --table-frames) TABLE_FRAMES=$2; shift 2 ;;
    --check) CHECK=1; shift ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
if [ "$(id -u)" != 0 ] || ! ip netns add psl_probe 2>/dev/null; then
  echo "SKIPPED: simulated hosts need root and network namespaces (ip netns)" >&2
  exit 77
fi
ip netns del psl_probe
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
BIN=$PSL_BUILD/bin
export LP_NUM_THREADS=1

# one MPI test across the namespaces: "name command...", result appended to $1/tests.txt
hosts_test() {
  local dir=$1 name=$2
  shift 2
  local t0 rc=0
  t0=$(date +%s.%N)
  PSL_HOSTS_TIMEOUT=300 psl_hosts_run "$NP" "$@" >"$dir/$name.log" 2>&1 || rc=$?
  echo "$name $rc $(echo "$t0 $(date +%s.%N)" | awk '{ print $2 - $1 }')" >>"$dir/tests.txt"
  [ $rc = 0 ] || { echo "  $name FAILED (exit $rc), last lines:"; tail -n 15 "$dir/$name.log"; }
}

hosts_bench() {
  local json=$1 np=$2 frames=${3:-$FRAMES}
  local log=${json%.json}.log
  psl_hosts_run "$np" "$BIN/psl_bench_stripes" \
    --width 800 --height 800 --volume 128 --frames "$frames" --degrees 10 --link-replay \
    --json "$json" >"$log" 2>&1 || { tail -n 30 "$log"; return 1; }
}

root_rx_bytes() {
  ip -n psl_h0 -j -s link show psl_v0 | /usr/bin/python3 -c \
    'import json,sys; print(json.load(sys.stdin)[0]["stats64"]["rx"]["bytes"])'
}

run_all() {
  local most=$NP g np dir rx0
  for np in $TABLE_RANKS; do [ "$np" -gt "$most" ] && most=$np; done
  psl_hosts_up "$most"
  echo "one rank (local, no network): the speedups' baseline"
  mpirun --allow-run-as-root -np 1 -x LP_NUM_THREADS -x DISPLAY "$BIN/psl_bench_stripes" \
    --width 800 --height 800 --volume 128 --frames "$FRAMES" --degrees 10 \
    --json "$OUT/np1.json" >"$OUT/np1.log" 2>&1 || { tail -n 30 "$OUT/np1.log"; return 1; }
  for g in $LINKS; do
    dir=$OUT/link$g
    mkdir -p "$dir"
    psl_hosts_shape "$g"
    tc -n psl_sw qdisc show dev psl_p0 >"$dir/qdisc.txt"
    echo "link $g Gbit/s: MPI tests at $NP ranks across $most namespaces"
    : >"$dir/tests.txt"
    hosts_test "$dir" seam.teapot "$BIN/TestSurfaceLICMPI" --scene teapot
    hosts_test "$dir" seam.slice "$BIN/TestSurfaceLICMPI" --scene slice
    hosts_test "$dir" faults "$BIN/TestSurfaceLICFaults"
    hosts_test "$dir" bricked.teapot "$BIN/TestSurfaceLICMPI" --scene teapot --bricked
    echo "link $g Gbit/s: Table 2.1 benchmark at $NP ranks, $FRAMES frames a mode"
    rx0=$(root_rx_bytes)
    hosts_bench "$dir/np$NP.json" "$NP" || return 1
    echo $(($(root_rx_bytes) - rx0)) >"$dir/root_rx_bytes.txt"
  done
  g=${LINKS%% *}
  for np in $TABLE_RANKS; do
    [ "$np" = "$NP" ] && continue
    echo "link $g Gbit/s: Table 2.1 benchmark at $np ranks"
    psl_hosts_shape "$g"
    hosts_bench "$OUT/link$g/np$np.json" "$np" "${TABLE_FRAMES:-$FRAMES}" || return 1
  done
}
psl_with_display run_all
psl_hosts_down
CHECKARG=()
[ "$CHECK" = 1 ] && CHECKARG=(--check)
/usr/bin/python3 "$PSL_ROOT/Testing/Benchmarks/hosts_report.py" "$OUT" --ranks "$NP" "${CHECKARG[@]}"
