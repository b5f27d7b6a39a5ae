"""Report of scripts/bench pv-ranks: ParaView (pvbatch) at 1..N ranks, ours and the built-in.

    pv_ranks_report.py OUTDIR [--bandwidth-mbps 800]

Reads OUTDIR/<tag>_np<N>_<ours|builtin>_rank<r>.json (pv_rank_scaling.py; tag rep<k> for the
repetitions of the build under test, base-rep<k> for a second build's runs, when given) and
writes OUTDIR/summary.json, OUTDIR/table.md and OUTDIR/pv_ranks.png.

The model, as in the reference's Table 2.1, since more than 2 ranks share this machine's 2
cores: a rank's cost in a frame is its process CPU time during Render() less the CPU time its
main thread spent inside MPI calls (Open MPI polls while it waits), IceT's share included, plus
the bytes it sent over the link (800 MB/s); the modelled frame is the largest rank's cost. Each
configuration's figure is the median over its frames, then the median over the repetitions.
Speedup = modelled 1-rank frame / modelled N-rank frame, same representation and view size.
"""
import argparse
import glob
import json
import os
import re
import statistics

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--bandwidth-mbps", type=float, default=800.0)
args = ap.parse_args()
BW = args.bandwidth_mbps * 1e6
med = statistics.median


def load():
    runs = {}  # (variant, tag, rep, n) -> [rank dicts]
    pat = re.compile(r"(.+)_np(\d+)_(ours|builtin)_rank(\d+)\.json$")
    for path in glob.glob(os.path.join(args.out, "*_rank*.json")):
        m = pat.search(os.path.basename(path))
        if not m:
            continue
        tag, n, rep, r = m.group(1), int(m.group(2)), m.group(3), int(m.group(4))
        variant = "base" if tag.startswith("base-") else "new"
        runs.setdefault((variant, tag, rep, n), {})[r] = json.load(open(path))
    return runs


def stage_times(summary):
    """{rank: {stage: ms}} from the pass's frame summary."""
    out = {}
    part = summary.split("stage CPU (ms):", 1)
    if len(part) < 2:
        return out
    for chunk in part[1].split(";"):
        m = re.match(r"\s*rank (\d+)(.*)", chunk)
        if not m:
            continue
        stages = {}
        for item in m.group(2).split(","):
            kv = item.strip().rsplit(" ", 1)
            if len(kv) == 2:
                try:
                    stages[kv[0]] = float(kv[1])
                except ValueError:
                    pass
        out[int(m.group(1))] = stages
    return out


def analyse_run(ranks, size):
    """One run (all its ranks) at one view size: per-frame model and per-rank medians."""
    n = len(ranks)
    frames = len(ranks[0]["sizes"][size])
    modelled, critical, wall = [], [], []
    per_rank = {k: [[] for _ in range(n)] for k in
                ("compute", "bytes", "icet", "read_icet", "mpi_wall")}
    for f in range(frames):
        costs = []
        for r in range(n):
            fr = ranks[r]["sizes"][size][f]
            compute = fr["cpu_s"] - fr["mpi_cpu_s"]
            costs.append(compute + fr["bytes_sent"] / BW)
            per_rank["compute"][r].append(compute)
            per_rank["bytes"][r].append(fr["bytes_sent"])
            per_rank["icet"][r].append(fr.get("icet_cpu_s", 0.0))
            per_rank["read_icet"][r].append(fr.get("read_icet_cpu_s", 0.0))
            per_rank["mpi_wall"][r].append(fr["mpi_wall_s"])
        modelled.append(max(costs))
        critical.append(costs.index(max(costs)))
        wall.append(ranks[0]["sizes"][size][f]["wall_s"])
    stages = {}
    for f in range(frames):
        summary = ranks[0]["sizes"][size][f].get("summary") or ""
        for r, st in stage_times(summary).items():
            for k, v in st.items():
                stages.setdefault(r, {}).setdefault(k, []).append(v)
    return {
        "modelled_ms": 1e3 * med(modelled),
        "wall_ms": 1e3 * med(wall),
        "critical_rank": max(set(critical), key=critical.count),
        "compute_ms": [1e3 * med(v) for v in per_rank["compute"]],
        "bytes_sent_kB": [1e-3 * med(v) for v in per_rank["bytes"]],
        "icet_cpu_ms": [1e3 * med(v) for v in per_rank["icet"]],
        "icet_readback_cpu_ms": [1e3 * med(v) for v in per_rank["read_icet"]],
        "stage_cpu_ms": {str(r): {k: med(v) for k, v in st.items()} for r, st in stages.items()},
    }


runs = load()
if not runs:
    raise SystemExit("no pv_rank_scaling results in " + args.out)
for key, ranks in runs.items():
    if set(ranks) != set(range(key[3])):
        raise SystemExit("incomplete run %s: ranks %s" % (key, sorted(ranks)))
    fr = ranks[0]["sizes"][next(iter(ranks[0]["sizes"]))][0]
    if key[3] > 1 and fr["mpi_calls"] == 0:
        raise SystemExit("run %s: psl_mpi_meter was not preloaded (no MPI calls counted)" % (key,))

configs = {}  # (variant, rep, size, n) -> [analysis per repetition]
scene = None
for (variant, tag, rep, n), ranks in sorted(runs.items()):
    ordered = [ranks[r] for r in range(n)]
    scene = scene or {k: ordered[0].get(k) for k in
                      ("resolution", "triangles_total", "cells_total", "points_total", "steps")}
    for size in ordered[0]["sizes"]:
        configs.setdefault((variant, rep, size, n), []).append(analyse_run(ordered, size))

rows = []
for (variant, rep, size, n), reps in sorted(configs.items(),
                                             key=lambda kv: (kv[0][0], kv[0][1], kv[0][2], kv[0][3])):
    rows.append({
        "variant": variant, "representation": rep, "size": size, "ranks": n,
        "repetitions": len(reps),
        "modelled_ms": med([a["modelled_ms"] for a in reps]),
        "modelled_ms_each": [a["modelled_ms"] for a in reps],
        "wall_ms": med([a["wall_ms"] for a in reps]),
        "max_compute_ms": med([max(a["compute_ms"]) for a in reps]),
        "max_bytes_sent_kB": med([max(a["bytes_sent_kB"]) for a in reps]),
        "nonroot_icet_ms": med([med([a["icet_cpu_ms"][r] + a["icet_readback_cpu_ms"][r]
                                     for r in range(1, n)]) for a in reps]) if n > 1 else 0.0,
        "nonroot_icet_share": med([med([(a["icet_cpu_ms"][r] + a["icet_readback_cpu_ms"][r]) /
                                        a["compute_ms"][r] for r in range(1, n)])
                                   for a in reps]) if n > 1 else 0.0,
        "root_icet_ms": med([a["icet_cpu_ms"][0] + a["icet_readback_cpu_ms"][0] for a in reps]),
        "last_repetition": reps[-1],
    })


def image_match(variant, rep, size, n):
    """The start view at n ranks against the separate 1-rank run of the same repetition: the
    share of pixels within 1/255 and the largest difference, per repetition (None without
    numpy/PIL or the images)."""
    try:
        import numpy as np
        from PIL import Image
    except ImportError:
        return None
    out = []
    for path in sorted(glob.glob(os.path.join(args.out, "*_np%d_%s_%s.png" % (n, rep, size)))):
        tag = os.path.basename(path).split("_np")[0]
        ref = os.path.join(args.out, "%s_np1_%s_%s.png" % (tag, rep, size))
        if tag.startswith("base-") != (variant == "base") or not os.path.exists(ref):
            continue
        a = np.asarray(Image.open(ref).convert("RGB")).astype(int)
        b = np.asarray(Image.open(path).convert("RGB")).astype(int)
        if a.shape != b.shape:
            continue
        d = np.abs(a - b).max(axis=2)
        out.append({"tag": tag, "within_1_of_255": float((d <= 1).mean()), "max": int(d.max())})
    return out or None


for r in rows:
    r["image_vs_1_rank"] = image_match(r["variant"], r["representation"], r["size"], r["ranks"]) \
        if r["ranks"] > 1 else None
one = {(r["variant"], r["representation"], r["size"]): r["modelled_ms"]
       for r in rows if r["ranks"] == 1}
for r in rows:
    base = one.get((r["variant"], r["representation"], r["size"])) or \
        one.get(("new", r["representation"], r["size"]))
    r["speedup"] = base / r["modelled_ms"] if base else None

summary = {
    "benchmark": "scripts/bench pv-ranks",
    "scene": scene,
    "bandwidth_MBps": args.bandwidth_mbps,
    "model": "max over ranks of (process CPU in Render() - main thread's CPU inside MPI calls "
             "+ bytes sent / bandwidth); median over frames, then over repetitions",
    "configs": rows,
}
top = max(r["ranks"] for r in rows)
summary["at_top_ranks"] = {
    "%s %s" % (r["representation"], r["size"]): {"ranks": r["ranks"], "speedup": r["speedup"],
                                                  "modelled_ms": r["modelled_ms"]}
    for r in rows if r["ranks"] == top and r["variant"] == "new"}
with open(os.path.join(args.out, "summary.json"), "w") as f:
    json.dump(summary, f, indent=1)

lines = ["| build | representation | view | ranks | modelled frame (ms) | speedup | wall frame "
         "(ms) | largest rank's CPU (ms) | largest rank's bytes sent (KB) | IceT on the other "
         "ranks: CPU (ms), share of the rank's | IceT on the root (ms) | image vs the 1-rank run: "
         "within 1/255, max |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|"]
for r in rows:
    im = r["image_vs_1_rank"]
    match = "%.4f%%, %d" % (100 * min(m["within_1_of_255"] for m in im),
                            max(m["max"] for m in im)) if im else "-"
    lines.append("| %s | %s | %s | %d | %.1f | %s | %.0f | %.1f | %.0f | %s | %.2f | %s |" % (
        "this" if r["variant"] == "new" else "base", r["representation"], r["size"], r["ranks"],
        r["modelled_ms"], "%.2fx" % r["speedup"] if r["speedup"] else "-", r["wall_ms"],
        r["max_compute_ms"], r["max_bytes_sent_kB"],
        "%.2f, %.1f%%" % (r["nonroot_icet_ms"], 100 * r["nonroot_icet_share"])
        if r["ranks"] > 1 else "-", r["root_icet_ms"], match))
table = "\n".join(lines) + "\n"
with open(os.path.join(args.out, "table.md"), "w") as f:
    f.write(table)
print(table)

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    for (rep, size), style in {("ours", "800x800"): "o-", ("ours", "1920x1080"): "s-",
                               ("builtin", "800x800"): "o--",
                               ("builtin", "1920x1080"): "s--"}.items():
        pts = sorted((r["ranks"], r["modelled_ms"], r["speedup"]) for r in rows
                     if r["variant"] == "new" and r["representation"] == rep and r["size"] == size)
        if not pts:
            continue
        label = "%s %s" % ("ours" if rep == "ours" else "built-in", size)
        a1.plot([p[0] for p in pts], [p[1] for p in pts], style, label=label)
        a2.plot([p[0] for p in pts], [p[2] or 0 for p in pts], style, label=label)
    ns = sorted({r["ranks"] for r in rows})
    a2.plot(ns, ns, ":", color="gray", label="ideal")
    a1.set_xlabel("ranks")
    a1.set_ylabel("modelled frame (ms)")
    a1.set_yscale("log")
    a2.set_xlabel("ranks")
    a2.set_ylabel("modelled speedup")
    for a in (a1, a2):
        a.set_xticks(ns)
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle("pvbatch, %s triangles distributed, RK4 40 steps, LP_NUM_THREADS=1" % (
        scene.get("triangles_total") if scene else "?"))
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "pv_ranks.png"), dpi=110)
except ImportError:
    print("(matplotlib missing: no plot)")
