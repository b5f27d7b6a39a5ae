"""Report of scripts/bench equal: ours against the built-in at equal settings, one pvbatch rank.

    equal_report.py OUT

Reads OUT/rep<k>_<scene>_<ours|builtin>.json (pv_equal_settings.py), writes OUT/summary.json,
OUT/table.md and OUT/equal.png. Each run's figure is its median frame; the configuration's the
median over the repetitions. Covered pixels: the non-black pixels of ours' start view.
"""
import glob
import json
import os
import re
import statistics
import sys

out = sys.argv[1]
med = statistics.median
runs = {}
for path in glob.glob(os.path.join(out, "rep*_*.json")):
    m = re.match(r"rep(\d+)_(teapot|slice)_(ours|builtin|ours-rk2)\.json$", os.path.basename(path))
    if m:
        d = json.load(open(path))
        runs.setdefault((m.group(2), m.group(3)), []).append(med(d["frames_s"]))
if not runs:
    sys.exit("no pv_equal_settings results in " + out)


def covered(scene):
    try:
        import numpy as np
        from PIL import Image
    except ImportError:
        return None
    pngs = sorted(glob.glob(os.path.join(out, "rep*_%s_ours.png" % scene)))
    if not pngs:
        return None
    a = np.asarray(Image.open(pngs[0]).convert("RGB")).astype(int)
    return int((a.max(axis=2) > 0).sum())


# the figures before this round (same settings, same machine, other sessions)
previous = {"slice": "1.8-2.2x (0.62-0.65 s against 1.11-1.46 s)",
            "teapot": "2.75x (scripts/bench builtin, the pass alone)"}
targets = {"slice": 2.5, "teapot": 3.0}
rows = []
for scene in ("teapot", "slice"):
    if (scene, "ours") not in runs or (scene, "builtin") not in runs:
        continue
    o, b = med(runs[(scene, "ours")]), med(runs[(scene, "builtin")])
    px = covered(scene)
    rows.append({"scene": scene, "ours_ms": 1e3 * o, "builtin_ms": 1e3 * b,
                 "ours_ms_each": [1e3 * v for v in runs[(scene, "ours")]],
                 "builtin_ms_each": [1e3 * v for v in runs[(scene, "builtin")]],
                 "speedup": b / o, "target": targets[scene], "met": b / o >= targets[scene],
                 "covered_px": px, "ours_us_per_covered_px": 1e6 * o / px if px else None,
                 "previous": previous[scene]})
    if (scene, "ours-rk2") in runs:
        o2 = med(runs[(scene, "ours-rk2")])
        rows[-1].update({"ours_rk2_ms": 1e3 * o2, "speedup_equal_error": b / o2,
                         "ours_rk2_ms_each": [1e3 * v for v in runs[(scene, "ours-rk2")]]})
summary = {"benchmark": "scripts/bench equal", "settings": "RK4, 40 steps of 0.25 px each way, "
           "single pass, no contrast, normalised, 800x800, one pvbatch rank, LP_NUM_THREADS=1",
           "rows": rows}
json.dump(summary, open(os.path.join(out, "summary.json"), "w"), indent=1)
lines = ["| scene | covered px | ours RK4 (ms) | built-in (ms) | built-in / ours | target | previous "
         "| ours RK2 (ms): equal image error | built-in / ours RK2 (target 4x) |",
         "|---|---|---|---|---|---|---|---|---|"]
for r in rows:
    lines.append("| %s | %s | %.0f | %.0f | **%.2fx** | %.1fx (%s) | %s | %s | %s |" % (
        r["scene"], r["covered_px"], r["ours_ms"], r["builtin_ms"], r["speedup"], r["target"],
        "met" if r["met"] else "not met", r["previous"],
        "%.0f" % r["ours_rk2_ms"] if "ours_rk2_ms" in r else "-",
        "**%.2fx**" % r["speedup_equal_error"] if "ours_rk2_ms" in r else "-"))
table = "\n".join(lines) + "\n"
open(os.path.join(out, "table.md"), "w").write(table)
print(table)
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.6))
    xs = range(len(rows))
    ax.bar([x - 0.2 for x in xs], [r["ours_ms"] for r in rows], 0.4, label="ours")
    ax.bar([x + 0.2 for x in xs], [r["builtin_ms"] for r in rows], 0.4, label="built-in")
    if all("ours_rk2_ms" in r for r in rows):
        ax.plot([x - 0.2 for x in xs], [r["ours_rk2_ms"] for r in rows], "k_", markersize=22,
                label="ours, RK2 (equal image error)")
    for x, r in zip(xs, rows):
        ax.text(x, max(r["ours_ms"], r["builtin_ms"]), "%.2fx" % r["speedup"], ha="center",
                va="bottom")
    ax.set_xticks(list(xs))
    ax.set_xticklabels([r["scene"] for r in rows])
    ax.set_ylabel("frame (ms), median")
    ax.set_title("equal settings, one pvbatch rank (RK4, 40 x 0.25 px)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "equal.png"), dpi=110)
except ImportError:
    print("(matplotlib missing: no plot)")
