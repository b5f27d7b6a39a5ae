#!/usr/bin/env bash
# Frame-time stability and scaling of the "Parallel Surface LIC" representation in pvbatch (the
# ParaView fidelity issue, item 4): the 800x800 Wavelet slice (286k covered pixels), a still
# camera, F frames per run; Euler / RK2 / RK4, contrast off and LIC Only, Distributed and
# Replicated; 1 rank and 2 ranks with each balancer; R repetitions, interleaved within one session
# per setting (the balancers take turns); ParaView's built-in alongside. Single-threaded
# ranks (LP_NUM_THREADS=1). Writes OUT/summary.json, OUT/table.md and OUT/frames.png.
#   scripts/bench pv-frames [OUT] [--frames F] [--reps R] [--integrators "Euler RK2 RK4"]
#                          [--deliveries "Distributed Replicated"]
source "$(dirname "${BASH_SOURCE[0]}")/../_common.sh"
psl_install
psl_build
OUT=${1:-$PSL_ROOT/out/bench-pv-frames}
[ $# -gt 0 ] && shift
FRAMES=36 REPS=3 INTEGS="Euler RK2 RK4" DELIVS="Distributed Replicated"
while [ $# -gt 0 ]; do
  case "$1" in
    --frames) FRAMES=$2; shift 2 ;;
    --reps) REPS=$2; shift 2 ;;
    --integrators) INTEGS=$2; shift 2 ;;
    --deliveries) DELIVS=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
PLUGIN="$PSL_BUILD/lib/paraview-5.11/plugins/ParallelSurfaceLIC/ParallelSurfaceLIC.so"
SCRIPT="$PSL_ROOT/Testing/Benchmarks/pv_frame_times.py"
export LP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
: >"$OUT/runs.txt"
one() { # prefix (integrator|contrast|delivery|ranks), command...: one session (again when a
  # rank lost the X display race); its runs' times
  local prefix=$1; shift
  for attempt in 1 2 3 4 5 6; do
    "$@" >"$OUT/last.log" 2>&1
    if grep -q "^times|" "$OUT/last.log"; then
      grep "^times|" "$OUT/last.log" | awk -F'|' -v p="$prefix" '{print p "|" $2 "|times " $3}' \
        >>"$OUT/runs.txt"
      return 0
    fi
    grep -q "bad X server connection" "$OUT/last.log" || { tail -n 20 "$OUT/last.log"; return 1; }
    sleep 2
  done
  return 1
}
two_ranks() { mpirun --oversubscribe -x LP_NUM_THREADS -x DISPLAY -np 2 \
  sh "$PSL_ROOT/Testing/Python/stagger.sh" pvbatch --symmetric "$@"; }
run_all() {
  # one session per setting, its repetitions and balancers interleaved inside it
  for contrast in Off LIC_Only; do
    one "built-in|$contrast|-|1" pvbatch "$SCRIPT" "$PLUGIN" rep=builtin "contrast=$contrast" \
      "frames=$FRAMES" "reps=$REPS" || return 1
    one "built-in|$contrast|-|2" two_ranks "$SCRIPT" "$PLUGIN" rep=builtin "contrast=$contrast" \
      "frames=$FRAMES" "reps=$REPS" || return 1
  done
  for integ in $INTEGS; do
    for contrast in Off LIC_Only; do
      one "$integ|$contrast|-|1" pvbatch "$SCRIPT" "$PLUGIN" "integ=$integ" \
        "contrast=$contrast" "frames=$FRAMES" "reps=$REPS" || return 1
      for deliv in $DELIVS; do
        one "$integ|$contrast|$deliv|2" two_ranks "$SCRIPT" "$PLUGIN" "integ=$integ" \
          "contrast=$contrast" "deliv=$deliv" "lbs=Pixel counting,Time based,Static stripes" \
          "frames=$FRAMES" "reps=$REPS" || return 1
      done
    done
  done
}
psl_with_display run_all || psl_fail "scripts/bench pv-frames" "$OUT/last.log"
/usr/bin/python3 - "$OUT" <<'PY'
import json, statistics as S, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out = sys.argv[1]
runs = {}
for line in open(out + "/runs.txt"):
    integ, contrast, deliv, np, lb, times = line.strip().split("|")
    t = [float(x) for x in times.split()[1:]]
    runs.setdefault((integ, contrast, deliv, int(np), lb), []).append(t)
rows, summary = [], []
for key, reps in sorted(runs.items()):
    steady = [x for t in reps for x in t[3:]]
    med = S.median(steady)
    # the acceptance's "no frame above 1.25x the run's median": each run against its own median
    summary.append({"integrator": key[0], "contrast": key[1].replace("_", " "), "delivery": key[2],
                    "ranks": key[3], "balancing": key[4], "repetitions": len(reps),
                    "median_s": med,
                    "worst_over_median": max(max(t[3:]) / S.median(t[3:]) for t in reps),
                    "rep_medians_s": [S.median(t[3:]) for t in reps], "frames_s": reps})
one = {(s["integrator"], s["contrast"]): s["median_s"] for s in summary if s["ranks"] == 1}
static = {(s["integrator"], s["contrast"], s["delivery"]): s["median_s"] for s in summary
          if s["balancing"] == "Static stripes"}
lines = ["| integrator | contrast | delivery | ranks | balancing | median (s) | vs 1 rank | vs static | worst / median |",
         "|---|---|---|---|---|---|---|---|---|"]
for s in summary:
    k1 = (s["integrator"], s["contrast"])
    ks = (s["integrator"], s["contrast"], s["delivery"])
    s["vs_one_rank"] = s["median_s"] / one[k1] if k1 in one else None
    s["vs_static"] = s["median_s"] / static[ks] if ks in static and s["ranks"] > 1 else None
    lines.append("| %s | %s | %s | %d | %s | %.3f | %s | %s | %.2f |" % (
        s["integrator"], s["contrast"], s["delivery"], s["ranks"], s["balancing"], s["median_s"],
        "%.2f" % s["vs_one_rank"] if s["vs_one_rank"] else "-",
        "%.3f" % s["vs_static"] if s["vs_static"] else "-", s["worst_over_median"]))
ours = [s for s in summary if s["integrator"] != "built-in"]
two = [s["vs_one_rank"] for s in ours if s["ranks"] == 2]
dyn = [s["vs_static"] for s in ours if s["ranks"] == 2 and s["balancing"] != "Static stripes"]
worst = max(s["worst_over_median"] for s in ours)
lines += ["", "Ours: worst frame / its run's median at most %.2f (bound 1.25); 2 ranks / 1 rank "
          "%.2f..%.2f (bound 0.75); dynamic / static %.3f..%.3f (bound 1.05)." % (
              worst, min(two), max(two), min(dyn), max(dyn))]
json.dump(summary, open(out + "/summary.json", "w"), indent=1)
open(out + "/table.md", "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
fig, ax = plt.subplots(figsize=(9, 5))
for s in summary:
    if s["ranks"] == 2 and s["balancing"] == "Pixel counting":
        for t in s["frames_s"]:
            ax.plot(range(3, len(t)), t[3:], lw=0.8,
                    label="%s %s %s" % (s["integrator"], s["contrast"], s["delivery"]))
ax.set_xlabel("frame")
ax.set_ylabel("frame time (s), 2 ranks, pixel counting")
ax.legend(fontsize=6, ncol=2)
fig.savefig(out + "/frames.png", dpi=110)
PY
