"""The table, JSON and plot of `scripts/soak --hangs` (OUT/runs.txt: one "mode outcome" a run).

    python3 hang_report.py OUT
"""
import json
import os
import sys

out = sys.argv[1]
counts = {}
with open(os.path.join(out, "runs.txt")) as f:
    for line in f:
        mode, outcome = line.split()
        c = counts.setdefault(mode, {"ok": 0, "hang": 0, "failed": 0, "xrace": 0})
        c[outcome] += 1
with open(os.path.join(out, "hangs.json"), "w") as f:
    json.dump(counts, f, indent=1)
print("| mode | runs | hangs | other failures | X races (rerun) |")
print("|---|---|---|---|---|")
for mode, c in counts.items():
    print("| %s | %d | %d | %d | %d |" % (mode, c["ok"] + c["hang"] + c["failed"], c["hang"],
                                         c["failed"], c["xrace"]))
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 3))
    modes = list(counts)
    ax.bar(modes, [counts[m]["ok"] for m in modes], label="ended")
    ax.bar(modes, [counts[m]["hang"] for m in modes], bottom=[counts[m]["ok"] for m in modes],
           label="hung")
    ax.set_ylabel("runs")
    ax.tick_params(axis="x", labelrotation=30, labelsize=7)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "hangs.png"), dpi=90)
except ImportError:
    print("(matplotlib missing: no plot)")
