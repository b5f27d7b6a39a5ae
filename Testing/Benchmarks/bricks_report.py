#!/usr/bin/python3
"""Bricking benchmark report: DIR/<config>_rep<k>.json (or DIR/<config>.json) from
psl_bench_stripes, configs replicated_128, bricked_128, bricked_128_k2 (two bricks a rank),
bricked_512 and bricked_768 (scripts/bench bricks --with-768; its last frame is not compared with a
one-rank render, which would need the whole 5.4 GB field on the root). Modelled frame time per frame = the root's pixel count + max over ranks of its
stage CPU times (the brick stage included) + the root's assembly + the stripe bytes over 800 MB/s
+ the largest per-rank bytes of brick pieces over 800 MB/s; the mean over frames of a run, the
median over repetitions. Writes
DIR/summary.json and DIR/table.md and prints the table."""
import json
import os
import statistics
import sys

IB = 800e6


def model(fr):
    pr = fr["per_rank"]
    work = []
    for i, r in enumerate(pr):
        w = (r.get("noise", 0) + r.get("brick", 0) + r["projection"] + r.get("colors", 0) + r["lic"]
             + r["shade"])
        w += r["delegate"] if i == 0 else r["readback"] + r["encode"]
        work.append(w)
    stripes = sum(r["bytes"] for r in pr[1:])
    bricks = max(r.get("brick.bytes", 0) for r in pr)
    t = pr[0]["count"] + max(work) + pr[0]["decode"] + pr[0]["composite"] + (stripes + bricks) / IB
    return t, stripes, sum(r.get("brick.bytes", 0) for r in pr)


CONFIGS = ("replicated_128", "bricked_128", "bricked_128_k2", "bricked_512", "bricked_768")
LABELS = {"replicated_128": "replicated 128^3", "bricked_128": "bricked 128^3",
          "bricked_128_k2": "bricked 128^3, 2 bricks a rank", "bricked_512": "bricked 512^3",
          "bricked_768": "bricked 768^3"}


def runs(out, name):
    """The JSON documents of one configuration: NAME.json, or NAME_rep<k>.json for repetitions."""
    single = os.path.join(out, name + ".json")
    reps = sorted(f for f in os.listdir(out) if f.startswith(name + "_rep") and f.endswith(".json"))
    docs = [json.load(open(os.path.join(out, f))) for f in reps]
    if not docs and os.path.exists(single):
        docs = [json.load(open(single))]
    return docs


def main():
    out = sys.argv[1]
    rows = []
    for name in CONFIGS:
        docs = runs(out, name)
        if not docs:
            continue
        for m in ("time", "pixel"):
            per_rep = [d for d in docs if d["modes"].get(m)]
            if not per_rep:
                continue
            rep_times = [statistics.mean(model(f)[0] for f in d["modes"][m]) for d in per_rep]
            frames = [f for d in per_rep for f in d["modes"][m]]
            last = per_rep[-1]["modes"][m][-1]["per_rank"]
            seams = [d["modes"].get(m + "_seam") for d in per_rep if d["modes"].get(m + "_seam")]
            worst = max(seams, key=lambda x: (x["max"], x["worst_band_mean"])) if seams else {}
            rows.append({
                "seam_max_255": worst.get("max"), "seam_worst_band_255": worst.get("worst_band_mean"),
                "seam_fraction_within_1": worst.get("fraction_within_1"),
                "config": name, "mode": m, "ranks": per_rep[0]["ranks"],
                "model_frame_s": statistics.median(rep_times), "model_frame_s_reps": rep_times,
                "stripe_bytes_per_frame": statistics.mean(model(f)[1] for f in frames),
                "brick_bytes_per_frame": statistics.mean(model(f)[2] for f in frames),
                "brick_stage_mean_s": statistics.mean(
                    statistics.mean(r.get("brick", 0) for r in f["per_rank"]) for f in frames),
                "field_texture_bytes_max": max(r["volume.texture.bytes"] for r in last),
                "field_host_bytes_max": max(r["volume.host.bytes"] for r in last),
                "rss_peak_bytes_max": max(r["rss.peak.bytes"] for r in last),
                "field_bytes_total": 12.0 * per_rep[0]["volume"] ** 3,
            })
    json.dump(rows, open(os.path.join(out, "summary.json"), "w"), indent=1)
    base = {r["mode"]: r["model_frame_s"] for r in rows if r["config"] == "replicated_128"}
    b128 = {r["mode"]: r["model_frame_s"] for r in rows if r["config"] == "bricked_128"}
    b512 = {r["mode"]: r["model_frame_s"] for r in rows if r["config"] == "bricked_512"}
    for r in rows:
        if r["mode"] in b512:
            r["vs_bricked_512"] = r["model_frame_s"] / b512[r["mode"]]
    lines = ["| field | mode | modelled frame (ms), median | per repetition | vs replicated 128^3 | vs bricked 128^3 | brick stage (ms, mean) | pieces KB/frame | stripes KB/frame | field texture / rank (MB) | of the whole field | peak RSS / rank (MB) | last frame vs one rank: max, worst band (1/255) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        rel = r["model_frame_s"] / base[r["mode"]] if r["mode"] in base else float("nan")
        relb = r["model_frame_s"] / b128[r["mode"]] if r["mode"] in b128 else float("nan")
        seam = ("%.0f, %.3f" % (r["seam_max_255"], r["seam_worst_band_255"])
                if r["seam_max_255"] is not None else "not checked")
        lines.append("| %s | %s | %.1f | %s | %.2fx | %.2fx | %.1f | %.0f | %.0f | %.1f | 1/%.1f | %.0f | %s |" % (
            LABELS[r["config"]], r["mode"], 1e3 * r["model_frame_s"],
            ", ".join("%.1f" % (1e3 * t) for t in r["model_frame_s_reps"]), rel, relb,
            1e3 * r["brick_stage_mean_s"], r["brick_bytes_per_frame"] / 1e3,
            r["stripe_bytes_per_frame"] / 1e3, r["field_texture_bytes_max"] / 1e6,
            r["field_bytes_total"] / max(r["field_texture_bytes_max"], 1), r["rss_peak_bytes_max"] / 1e6,
            seam))
    for r in rows:
        if r["config"] == "bricked_768" and "vs_bricked_512" in r:
            lines.append("\nbricked 768^3 against bricked 512^3, %s: %.3fx" % (r["mode"],
                                                                            r["vs_bricked_512"]))
    table = "\n".join(lines)
    open(os.path.join(out, "table.md"), "w").write(table + "\n")
    print(table)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 3.6))
        names = [LABELS[r["config"]].replace(", ", "\n") + "\n" + r["mode"] for r in rows]
        ax.bar(range(len(rows)), [1e3 * r["model_frame_s"] for r in rows],
               color=["tab:gray" if r["config"].startswith("rep") else "tab:blue" for r in rows])
        ax.set_xticks(range(len(rows)))
        ax.set_xticklabels(names, fontsize=7)
        ax.set_ylabel("modelled frame time (ms)")
        ax.set_title("8 ranks: replicated against bricked vector field")
        ax.grid(axis="y", alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "bricks.png"), dpi=110)
        print("plot:", os.path.join(out, "bricks.png"))
    except ImportError:
        print("matplotlib missing: no plot")


if __name__ == "__main__":
    main()
