#!/usr/bin/python3
"""Report of scripts/bench commits: two builds ("base", "new") measured interleaved.

Usage: commits_report.py DIR   (reads DIR/{base,new}/rep*/single.json, DIR/{base,new}/summary.json
                                from stripes_report.py and DIR/{base,new}/bricks/summary.json from
                                bricks_report.py; writes DIR/commits.json, DIR/table.md and
                                DIR/commits.png; prints the JSON and the table)

Per measure: the base's and the new build's value (medians over the repetitions), and new / base.
- single-rank frame: median frame time of psl_bench (the scene of scripts/bench builtin), median over reps;
- Table 2.1: the modelled 8-rank speedup (800 MB/s) of each balancing mode, and the modelled
  one-rank frame;
- bricking: the modelled 8-rank frame of the replicated and bricked 128^3 fields, and their ratio.
"""
import glob
import json
import os
import statistics
import sys


def single(d):
    times = []
    for f in sorted(glob.glob(os.path.join(d, "rep*", "single.json"))):
        times.append(statistics.median(json.load(open(f))["frame_times_s"]))
    return statistics.median(times) if times else None, times


def main():
    out = sys.argv[1]
    rows = []
    res = {}
    for which in ("base", "new"):
        s, per = single(os.path.join(out, which))
        st = json.load(open(os.path.join(out, which, "summary.json")))
        br = json.load(open(os.path.join(out, which, "bricks", "summary.json")))
        r = {"single_rank_frame_s": s, "single_rank_frame_s_reps": per,
             "one_rank_model_frame_s": st["one_rank_model_frame_s"]}
        for row in st["rows"]:
            if row["ranks"] == 8:
                r["speedup_8_" + row["mode"]] = row["speedup"]
                r["speedup_8_%s_reps" % row["mode"]] = row["speedup_per_repetition"]
        bm = {(b["config"], b["mode"]): b["model_frame_s"] for b in br}
        for m in ("time", "pixel"):
            if ("replicated_128", m) in bm and ("bricked_128", m) in bm:
                r["bricks_replicated_128_%s_s" % m] = bm[("replicated_128", m)]
                r["bricks_bricked_128_%s_s" % m] = bm[("bricked_128", m)]
                r["bricks_ratio_%s" % m] = bm[("bricked_128", m)] / bm[("replicated_128", m)]
        res[which] = r
    keys = [k for k in res["base"] if not k.endswith("_reps") and k in res["new"]]
    for k in keys:
        b, n = res["base"][k], res["new"][k]
        rows.append({"measure": k, "base": b, "new": n, "new_over_base": n / b if b else None})
    doc = {"builds": res, "rows": rows}
    json.dump(doc, open(os.path.join(out, "commits.json"), "w"), indent=1)
    print(json.dumps(rows))
    lines = ["| measure | base | new | new / base |", "|---|---|---|---|"]
    for r in rows:
        lines.append("| %s | %.4g | %.4g | %.3f |" % (r["measure"], r["base"], r["new"],
                                                     r["new_over_base"]))
    open(os.path.join(out, "table.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(8, 4))
        names = [r["measure"] for r in rows]
        ax.barh(names, [r["new_over_base"] for r in rows])
        ax.axvline(1.0, color="k", lw=0.8)
        ax.set_xlabel("new / base (1 = unchanged)")
        ax.set_title("scripts/bench commits: new build against base, interleaved")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "commits.png"), dpi=100)
    except ImportError:
        print("(matplotlib missing: no plot)")


if __name__ == "__main__":
    main()
