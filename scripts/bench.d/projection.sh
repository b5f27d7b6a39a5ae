#!/usr/bin/env bash
# The projection stage's two draw paths (psl_bench_projection: the mapper with shader
# replacements against the stage's own buffers) on point vectors, a vector volume and a rank's
# bricks, REPS interleaved repetitions a case, single-threaded, 800x800, each case run RUNS
# times. Writes JSON, a table and a plot to out/bench-projection/ (docs/design.md quotes it).
#   scripts/bench projection [RUNS] [REPS]     (default 2 runs of 21 repetitions: ~3 min)
source "$(dirname "${BASH_SOURCE[0]}")/../_common.sh"
psl_install
psl_build
RUNS=${1:-2}
REPS=${2:-21}
out=$PSL_ROOT/out/bench-projection
mkdir -p "$out"
run_all() {
  : >"$out/runs.jsonl"
  for run in $(seq "$RUNS"); do
    for c in "teapot-points points 1" "slice points 1" "teapot volume 1" "teapot bricks 1" \
             "teapot bricks 8"; do
      set -- $c
      LP_NUM_THREADS=1 "$PSL_BUILD/bin/psl_bench_projection" --scene "$1" --field "$2" \
        --bricks "$3" --reps "$REPS" | tail -1 >>"$out/runs.jsonl"
    done
  done
}
psl_with_display run_all
/usr/bin/python3 - "$out" <<'PY'
import json, statistics, sys
out = sys.argv[1]
runs = [json.loads(l) for l in open(f"{out}/runs.jsonl")]
cases = {}
for r in runs:
    label = r["scene"] + ", " + r["field"] + (f" ({r['volumes']} of 8)" if r["field"] == "bricks" else "")
    for c in r["cases"]:
        cases.setdefault((label, c["case"]), []).append(c)
rows = []
for (label, case), cs in cases.items():
    rows.append({"field": label, "rows": case,
                 "own_ms": statistics.median(c["own_ms"] for c in cs),
                 "mapper_ms": statistics.median(c["mapper_ms"] for c in cs),
                 "ratios": [round(c["mapper_ms"] / c["own_ms"], 3) for c in cs],
                 "own_triangles": cs[0]["own_triangles"], "mapper_triangles": cs[0]["mapper_triangles"],
                 "max_diff": max(c["max_diff"] for c in cs)})
json.dump(rows, open(f"{out}/bench_projection.json", "w"), indent=1)
print("| field | rows | own (ms) | mapper (ms) | mapper / own (each run) | triangles own / mapper | max diff |")
print("|---|---|---|---|---|---|---|")
for r in rows:
    print(f"| {r['field']} | {r['rows']} | {r['own_ms']:.2f} | {r['mapper_ms']:.2f} | "
          f"{', '.join(f'{x:.2f}' for x in r['ratios'])} | {r['own_triangles']} / {r['mapper_triangles']} | {r['max_diff']:.2g} |")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(9, 3.8))
    names = [f"{r['field']}\n{r['rows']}" for r in rows]
    ax.bar(range(len(rows)), [statistics.median(r["ratios"]) for r in rows], color="tab:blue")
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xticks(range(len(rows)), names, fontsize=6, rotation=30, ha="right")
    ax.set_ylabel("mapper / own buffers (time)")
    ax.set_title("Projection stage: vtkOpenGLPolyDataMapper with replacements vs own buffers")
    fig.tight_layout()
    fig.savefig(f"{out}/bench_projection.png", dpi=120)
    print(f"plot: {out}/bench_projection.png")
except ImportError:
    print("(matplotlib missing: no plot)")
PY
