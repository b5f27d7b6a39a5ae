#!/usr/bin/python3
"""Table 2.1 of the reference, from the JSON documents of psl_bench_stripes (one per rank count).

Usage: stripes_report.py DIR [--hosts HOSTS_DIR]
  (reads DIR/rep*/np*.json, or DIR/np*.json; writes DIR/summary.json, DIR/table.md,
  DIR/speedup.png; prints the table). --hosts: the output of scripts/bench hosts, whose speedups
  with the link measured over a 1 Gbit/s (simulated) network fill the last speedup column.

With several repetitions (rep1, rep2, ...: every rank count run once per repetition, interleaved)
each number is computed per repetition (speedups against that repetition's one-rank run) and the
median over the repetitions is reported.

Modelled frame time of a frame on N ranks (each rank's process CPU time, LP_NUM_THREADS=1):
  the root's pixel count (pixel counting only: every rank waits for the boundaries it gives)
  + max over ranks of its work (non-root: noise + projection + colors + lic + shade + readback +
    encode; root: delegate + noise + projection + colors + lic + shade; "colors", the mappers'
    draw of the surface colours, is recorded since the refactoring of issue 13: older runs lack it)
  + root assembly (decode + composite)
  + bytes sent to the root / link bandwidth (800 MB/s InfiniBand as in the reference). The
    column for a 1 Gbit/s link is measured, not assumed (scripts/bench hosts: ranks on simulated
    hosts, each frame's stripe bytes timed over the shaped link).
One rank: delegate + noise + projection + colors + lic + shade (no compositing). Speedup = mean frame time on one
rank / mean on N (the reference quotes frames per second over the revolution). Load-balance
efficiency = mean over frames of (mean / max of the per-rank LIC-stage time).
"""
import glob
import json
import os
import statistics
import sys

IB = 800e6
GIGE = 125e6
REFERENCE = {"static": 2.8, "time": 4.9, "pixel": 4.3}  # speedups at 8 nodes (Table 2.1)
MODES = ["static", "time", "pixel"]


def frame_model(fr, ranks, bandwidth):
    pr = fr["per_rank"]
    if ranks == 1:
        r = pr[0]
        return (r["delegate"] + r.get("noise", 0) + r["projection"] + r.get("colors", 0) + r["lic"]
                + r["shade"]), 0.0
    work = []
    for i, r in enumerate(pr):
        w = r.get("noise", 0) + r["projection"] + r.get("colors", 0) + r["lic"] + r["shade"]
        w += r["delegate"] if i == 0 else r["readback"] + r["encode"]
        work.append(w)
    count = pr[0]["count"]  # every rank waits for the root's pixel count (pixel counting only)
    assembly = pr[0]["decode"] + pr[0]["composite"]
    nbytes = sum(r["bytes"] for r in pr[1:])
    return count + max(work) + assembly + nbytes / bandwidth, nbytes


def efficiency(fr):
    lic = [r["lic"] for r in fr["per_rank"]]
    return statistics.mean(lic) / max(lic) if max(lic) > 0 else 1.0


def load(d):
    docs = {}
    for p in glob.glob(os.path.join(d, "np*.json")):
        with open(p) as f:
            doc = json.load(f)
        docs[doc["ranks"]] = doc
    return docs


def rows_of(docs, ratios):
    """Table rows of one repetition (one document per rank count). `ratios`: measured / modelled
    transfer over a 1 Gbit/s link per (ranks, mode); the frame over that link is this run's
    modelled frame with its bytes / 125 MB/s times the ratio in place of bytes / 800 MB/s."""
    if 1 not in docs:
        sys.exit("need np1.json for the speedups")
    base = [frame_model(fr, 1, IB)[0] for m in MODES for fr in docs[1]["modes"].get(m, [])]
    base_all = statistics.mean(base)
    base_wall = statistics.median(fr["wall"] for m in MODES for fr in docs[1]["modes"].get(m, []))
    rows = []
    for n in sorted(docs):
        for m in MODES:
            frames = docs[n]["modes"].get(m)
            if not frames:
                continue
            t_ib = statistics.mean(frame_model(fr, n, IB)[0] for fr in frames)
            t_ge = statistics.mean(frame_model(fr, n, GIGE)[0] for fr in frames)
            ratio = ratios.get((n, m))
            t_1g = None if ratio is None else statistics.mean(
                frame_model(fr, n, IB)[0] + frame_model(fr, n, IB)[1] * (ratio / GIGE - 1 / IB)
                for fr in frames)
            nbytes = statistics.mean(frame_model(fr, n, IB)[1] for fr in frames)
            raw = statistics.mean(sum(r["raw"] for r in fr["per_rank"][1:]) for fr in frames)
            eff = statistics.mean(efficiency(fr) for fr in frames) if n > 1 else 1.0
            wall = statistics.median(fr["wall"] for fr in frames)
            seam = docs[n]["modes"].get(m + "_seam", {})
            rows.append({
                "seam_fraction_within_1": seam.get("fraction_within_1", 1.0),
                "seam_max_255": seam.get("max", 0.0),
                "seam_worst_band_255": seam.get("worst_band_mean", 0.0),
                "ranks": n, "mode": m, "model_frame_s": t_ib, "model_frame_gige_s": t_ge,
                "speedup": base_all / t_ib, "speedup_gige": base_all / t_ge,
                "speedup_1gbit_measured": base_all / t_1g if t_1g else None,
                "fps_model": 1.0 / t_ib, "balance_efficiency": eff,
                "bytes_per_frame": nbytes, "raw_bytes_per_frame": raw,
                "wall_frame_s": wall, "wall_speedup": base_wall / wall,
                "one_rank_model_frame_s": base_all, "one_rank_wall_frame_s": base_wall,
            })
    return rows


def hosts_ratios(path):
    """(ranks, mode) -> measured / modelled transfer over 1 Gbit/s, from bench-hosts' summary."""
    if not path:
        return {}
    with open(os.path.join(path, "summary.json")) as f:
        doc = json.load(f)
    return {(row["ranks"], m): r for row in doc.get("table_2_1_measured_link", [])
            if row["gbit"] == 1 for m, r in row["measured_over_modelled"].items()}


def main():
    out = sys.argv[1]
    ratios = hosts_ratios(sys.argv[sys.argv.index("--hosts") + 1] if "--hosts" in sys.argv
                          else None)
    reps = sorted(glob.glob(os.path.join(out, "rep*")))
    per_rep = [rows_of(load(d), ratios) for d in reps] if reps else [rows_of(load(out), ratios)]
    # median over repetitions of every number, per (ranks, mode)
    rows = []
    for proto in per_rep[0]:
        same = [r for rr in per_rep for r in rr
                if r["ranks"] == proto["ranks"] and r["mode"] == proto["mode"]]
        row = {"ranks": proto["ranks"], "mode": proto["mode"], "repetitions": len(same)}
        for k, v in proto.items():
            if isinstance(v, (int, float)) and k != "ranks" and \
                    all(r.get(k) is not None for r in same):
                row[k] = statistics.median(r[k] for r in same)
        row["speedup_per_repetition"] = [r["speedup"] for r in same]
        rows.append(row)
    base_all = statistics.median(r["one_rank_model_frame_s"] for r in rows)
    base_wall = statistics.median(r["one_rank_wall_frame_s"] for r in rows)
    summary = {"one_rank_model_frame_s": base_all, "one_rank_wall_frame_s": base_wall,
               "interconnect_bytes_per_s": IB, "viewer_link_bytes_per_s": GIGE,
               "reference_speedup_8": REFERENCE, "rows": rows}
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    lines = ["| ranks | mode | modelled frame (ms) | speedup (IB) | speedup (1 Gbit/s, measured) "
             "| balance eff. "
             "| KB sent/frame (raw) | wall frame (ms) | wall speedup | seam: max, worst band (1/255) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        wall = "%.0f" % (1e3 * r["wall_frame_s"])
        wsp = "%.2f" % r["wall_speedup"] if r["ranks"] <= 2 else "(shared cores)"
        gbit = 1.0 if r["ranks"] == 1 else r.get("speedup_1gbit_measured")
        lines.append("| %d | %s | %.1f | %.2f | %s | %.3f | %.0f (%.0f) | %s | %s | %.0f, %.3f |" % (
            r["ranks"], r["mode"], 1e3 * r["model_frame_s"], r["speedup"],
            "%.2f" % gbit if gbit is not None else "-",
            r["balance_efficiency"], r["bytes_per_frame"] / 1e3, r["raw_bytes_per_frame"] / 1e3,
            wall, wsp, r["seam_max_255"], r["seam_worst_band_255"]))
    table = "\n".join(lines)
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(table + "\n")
    print(table)
    print("one rank: modelled %.1f ms, wall %.1f ms a frame (medians over %d repetition(s))"
          % (1e3 * base_all, 1e3 * base_wall, len(per_rep)))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4.2))
        ns = sorted({r["ranks"] for r in rows})
        ax.plot(ns, ns, "k:", label="ideal")
        names = {"static": "static", "time": "time-based", "pixel": "pixel counting"}
        for m, c in zip(MODES, ["tab:gray", "tab:blue", "tab:orange"]):
            pts = [(r["ranks"], r["speedup"]) for r in rows if r["mode"] == m]
            if pts:
                ax.plot(*zip(*pts), "o-", color=c, label="ours, " + names[m])
            ax.plot([8], [REFERENCE[m]], "s", color=c, markerfacecolor="none", markersize=9,
                    label="reference (8 nodes), " + names[m])
        ax.set_xlabel("ranks")
        ax.set_ylabel("speedup (modelled frame time, 800 MB/s)")
        ax.set_title("Sort-first stripes, 800x800, 128^3 field, rotating teapot")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "speedup.png"), dpi=110)
        print("plot:", os.path.join(out, "speedup.png"))
    except ImportError:
        print("matplotlib missing: no plot")


if __name__ == "__main__":
    main()
