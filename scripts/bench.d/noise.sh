#!/usr/bin/env bash
# The machine's frame-time noise without ParaView, GL or our code: 2 MPI ranks doing fixed work
# between barriers, 36 frames a run (the frame benchmark's shape, scripts/bench pv-frames).
# Counts the frames above 1.25x their run's median after 3 warm-up frames (issue 12 item 4's
# bound). Writes JSON, a table and a plot to build/noise/.
#   scripts/bench noise [RUNS] [WORK]     (default 30 runs, 40M iterations: ~0.15-0.2 s frames)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
out=$root/build/noise
mkdir -p "$out"
mpicc -O2 -o "$out/machine_noise" "$root/Testing/Benchmarks/machine_noise.c"
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
  mpirun --oversubscribe -np 2 "$out/machine_noise" "${1:-30}" "${2:-40000000}" >"$out/runs.jsonl"
/usr/bin/python3 - "$out" <<'PY'
import json, statistics, sys
out = sys.argv[1]
runs = [json.loads(l) for l in open(f"{out}/runs.jsonl")]
rows = []
for r in runs:
    f = r["frames"][3:]
    med = statistics.median(f)
    rows.append({"run": r["run"], "median_s": med, "worst_ratio": max(f) / med,
                 "frames_above_1.25x": sum(1 for x in f if x > 1.25 * med)})
summary = {"runs": len(rows), "runs_with_a_frame_above_1.25x": sum(1 for r in rows if r["frames_above_1.25x"]),
           "frames_above_1.25x": sum(r["frames_above_1.25x"] for r in rows),
           "frames": sum(len(r["frames"]) - 3 for r in runs),
           "worst_ratio": max(r["worst_ratio"] for r in rows),
           "median_range_s": [min(r["median_s"] for r in rows), max(r["median_s"] for r in rows)]}
json.dump({"summary": summary, "runs": rows}, open(f"{out}/machine_noise.json", "w"), indent=1)
print("| run | median (s) | worst / median | frames > 1.25x |\n|---|---|---|---|")
for r in rows:
    print(f"| {r['run']} | {r['median_s']:.4f} | {r['worst_ratio']:.2f} | {r['frames_above_1.25x']} |")
print(json.dumps(summary))
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 3.5))
    ratios = [x / r["median_s"] for run, r in zip(runs, rows) for x in run["frames"][3:]]
    ax.plot(ratios, ".", ms=3)
    ax.axhline(1.25, color="r", lw=0.8, label="1.25x the run's median")
    ax.set_xlabel("frame (runs one after another)"); ax.set_ylabel("frame / run median")
    ax.set_title("Fixed work on 2 ranks: the machine's own frame-time noise"); ax.legend()
    fig.tight_layout(); fig.savefig(f"{out}/machine_noise.png", dpi=100)
    print("plot:", f"{out}/machine_noise.png")
except ImportError:
    pass
PY
