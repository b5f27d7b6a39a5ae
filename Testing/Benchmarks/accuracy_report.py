#!/usr/bin/python3
"""Tables and plots of the error-against-run-time report (scripts/bench accuracy).

Usage: accuracy_report.py DIR   (reads DIR/accuracy.json from psl_accuracy_report and
                                 DIR/balance/*.json from psl_bench_stripes; writes
                                 DIR/summary.json, DIR/table.md, DIR/accuracy_pareto.png,
                                 DIR/decomposition.png, DIR/balancing.png; prints the tables)

Balancing (8 ranks, rotating teapot, see stripes_report.py for the frame model): balance
efficiency = mean over frames of mean / max of the per-rank LIC-stage time; the pixel count's
overhead is the root's count stage (every rank waits for it). The time-based runs start from
static stripes (no warm-up); frame 0 (shader compilation) is left out, frames 1-5 are the
convergence, frames 6.. the steady state.
"""
import glob
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from stripes_report import IB, GIGE, efficiency, frame_model  # noqa: E402

MARK = {"Euler": "o", "RK2": "s", "RK4": "^"}


def pareto(points):
    """Indices of the points (time, error) not dominated by another (faster and at least as good)."""
    keep = []
    for i, (t, e) in enumerate(points):
        if not any((t2 <= t and e2 <= e) and (t2 < t or e2 < e) for t2, e2 in points):
            keep.append(i)
    return keep


def integration_tables(acc, lines, summary):
    integ = acc["integration"]
    lines.append(
        "### Integration error: analytic fields on a plane (%dx%d, kernel time T = %g, %g rad of "
        "rotation), vectors not normalised\n" % (integ["size"], integ["size"], integ["kernel_time"],
                                                 integ["kernel_time"] * integ["rate"]))
    lines.append("| field | method | step h | steps | LIC stage (ms) | GPU end-point error px: mean / "
                 "p99 / max | specification (double): mean | image error /255: mean / p99.9 | "
                 "Pareto (image mean) |")
    lines.append("|---|---|---|---|---|---|---|---|---|")
    summary["integration"] = {}
    for f in integ["fields"]:
        runs = f["runs"]
        front = set(pareto([(r["lic_ms"], r["image"]["mean"]) for r in runs]))
        for i, r in enumerate(runs):
            ep = r["endpoint"]
            spec = r.get("endpoint_spec", {}).get("mean", float("nan"))
            lines.append("| %s | %s | %g | %d | %.1f | %.2g / %.2g / %.2g | %.2g | %.3f / %.2f | %s |"
                         % (f["field"], r["method"], r["step"], r["steps"], r["lic_ms"], ep["mean"],
                            ep["p99"], ep["max"], spec, r["image"]["mean"], r["image"]["p999"],
                            "yes" if i in front else ""))
        summary["integration"][f["field"]] = {
            "max_field_error_px": f["max_field_error_px"],
            "pareto_front": ["%s h=%g" % (runs[i]["method"], runs[i]["step"]) for i in sorted(front)]}
    lines.append("")
    sc = acc["scene"]
    lines.append("### Image error on the teapot in the tornado volume (%dx%d, normalised vectors, "
                 "kernel length %g px each way), against RK4 with 1000 steps of %g px\n" % (
                     sc["size"], sc["size"], sc["kernel_length_px"],
                     sc["kernel_length_px"] / 1000))
    lines.append("| method | step h (px) | steps | LIC stage (ms) | image error /255: mean / p99.9 / "
                 "max | Pareto (mean) |")
    lines.append("|---|---|---|---|---|---|")
    runs = sc["runs"]
    front = set(pareto([(r["lic_ms"], r["image"]["mean"]) for r in runs]))
    for i, r in enumerate(runs):
        lines.append("| %s | %g | %d | %.1f | %.3f / %.2f / %.0f | %s |" % (
            r["method"], r["step"], r["steps"], r["lic_ms"], r["image"]["mean"],
            r["image"]["p999"], r["image"]["max"], "yes" if i in front else ""))
    summary["scene"] = {"pareto_front": ["%s h=%g" % (runs[i]["method"], runs[i]["step"])
                                         for i in sorted(front)],
                        "runs": runs}
    lines.append("")


def scene_label(s):
    return s["scene"] + (", enhanced LIC" if s.get("enhanced") else "")


def decomposition_table(acc, lines, summary):
    dec = acc["decomposition"]
    lines.append("### Decomposition error: %d sort-first stripes against one rank (400x400, 40 "
                 "steps of 0.25 px)\n" % dec["stripes"])
    lines.append("| scene | zone scale | zone rows | extra rows projected (of the image) | "
                 "projection time, sum over stripes / one rank | within 1/255 | max /255 | worst "
                 "8-row band /255 | mean /255 |")
    lines.append("|---|---|---|---|---|---|---|---|---|")
    summary["decomposition"] = []
    for s in dec["scenes"]:
        for r in s["runs"]:
            im = r["image"]
            lines.append("| %s | %g | %d | %d (%.0f%%) | %.2fx | %.4f%% | %.0f | %.3f | %.4f |" % (
                scene_label(s), r["scale"], r["zone_rows"], r["extra_rows"],
                100.0 * r["extra_rows"] / s["height"],
                r["projection_ms_sum"] / s["projection_ms_one_rank"], 100 * im["within_1"],
                im["max"], im["worst_band"], im["mean"]))
            summary["decomposition"].append(dict(scene=s["scene"], enhanced=s.get("enhanced", False),
                                                 **r))
    lines.append("")


def load_balance(d):
    """name -> list of documents, one per repetition (balance/rep*/NAME.json)."""
    docs = {}
    paths = sorted(glob.glob(os.path.join(d, "balance", "rep*", "*.json")))
    for p in paths or sorted(glob.glob(os.path.join(d, "balance", "*.json"))):
        with open(p) as f:
            docs.setdefault(os.path.splitext(os.path.basename(p))[0], []).append(json.load(f))
    return docs


def one_run(doc, mode, first=0, last=None):
    frames = doc["modes"][mode][first:last]
    n = doc["ranks"]
    model = [frame_model(fr, n, IB)[0] for fr in frames]
    pr = [fr["per_rank"] for fr in frames]
    return {
        "frames": len(frames),
        "efficiency": statistics.mean(efficiency(fr) for fr in frames),
        "modelled_ms": 1e3 * statistics.mean(model),
        "count_ms": 1e3 * statistics.mean(p[0]["count"] for p in pr),
        "balance_ms": 1e3 * statistics.mean(p[0].get("balance", float("nan")) for p in pr),
        "bytes_per_frame": statistics.mean(sum(r["bytes"] for r in p[1:]) for p in pr),
        "raw_per_frame": statistics.mean(sum(r["raw"] for r in p[1:]) for p in pr),
        "encode_ms": 1e3 * statistics.mean(statistics.mean(r["encode"] for r in p[1:]) for p in pr),
        "decode_ms": 1e3 * statistics.mean(p[0]["decode"] for p in pr),
    }


def run_stats(docs, mode, first=0, last=None):
    """Each number: the median over the repetitions of its mean over the frames."""
    runs = [one_run(doc, mode, first, last) for doc in docs]
    out = {k: statistics.median(r[k] for r in runs) for k in runs[0]}
    out["repetitions"] = len(runs)
    out["efficiency_per_repetition"] = [r["efficiency"] for r in runs]
    return out


def balancing_tables(docs, lines, summary):
    ranks = next(iter(docs.values()))[0]["ranks"] if docs else 0
    reps = len(next(iter(docs.values()))) if docs else 0
    lines.append("### Pixel counting against its down-sampling factor (%d ranks, 800x800, 36 "
                 "rotating frames; medians of %d repetitions)\n" % (ranks, reps))
    lines.append("| count at 1/F | balance eff. | root's count (ms) | count / modelled frame | "
                 "balancer update (ms) | modelled frame (ms) |")
    lines.append("|---|---|---|---|---|---|")
    summary["pixel_factor"] = {}
    for f in (2, 3, 4, 5, 6, 8, 10):
        doc = docs.get("pixel_f%d" % f)
        if not doc:
            continue
        s = run_stats(doc, "pixel")
        summary["pixel_factor"][f] = s
        lines.append("| 1/%d | %.3f | %.2f | %.1f%% | %.3f | %.1f |" % (
            f, s["efficiency"], s["count_ms"], 100 * s["count_ms"] / s["modelled_ms"],
            s["balance_ms"], s["modelled_ms"]))
    lines.append("")
    lines.append("### Time-based balancing against its damping (%d ranks, from static stripes; "
                 "medians of %d repetitions)\n" % (ranks, reps))
    lines.append("| damping | eff. frames 1-5 | eff. frames 6.. | balancer update (ms) | "
                 "modelled frame, frames 6.. (ms) |")
    lines.append("|---|---|---|---|---|")
    summary["damping"] = {}
    for d in ("0.05", "0.25", "0.5", "0.75", "1.0"):
        doc = docs.get("time_d" + d)
        if not doc:
            continue
        steady = run_stats(doc, "time", 6)
        ce = run_stats(doc, "time", 1, 6)["efficiency"]
        summary["damping"][d] = {"convergence_efficiency": ce, "steady": steady}
        lines.append("| %s | %.3f | %.3f | %.3f | %.1f |" % (
            d, ce, steady["efficiency"], steady["balance_ms"], steady["modelled_ms"]))
    lines.append("")
    comp, raw = docs.get("pixel_f5"), docs.get("pixel_raw")
    if comp and raw:
        lines.append("### Stripe compression (%d ranks, pixel counting, per frame, all non-root "
                     "ranks together)\n" % ranks)
        lines.append("| stripes | KB sent | of raw | encode per rank (ms) | root decode (ms) | "
                     "transfer at 800 MB/s / 125 MB/s (ms) | modelled frame at 800 MB/s (ms) |")
        lines.append("|---|---|---|---|---|---|---|")
        summary["compression"] = {}
        for name, doc in (("raw (CompressStripes off)", raw), ("LZ4 (on)", comp)):
            s = run_stats(doc, "pixel")
            summary["compression"][name] = s
            lines.append("| %s | %.0f | %.3f | %.2f | %.2f | %.2f / %.1f | %.1f |" % (
                name, s["bytes_per_frame"] / 1024, s["bytes_per_frame"] / max(1, s["raw_per_frame"]),
                s["encode_ms"], s["decode_ms"], 1e3 * s["bytes_per_frame"] / IB,
                1e3 * s["bytes_per_frame"] / GIGE, s["modelled_ms"]))
        lines.append("")


def plots(d, acc, summary):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    integ = acc["integration"]
    fields = integ["fields"]
    fig, axes = plt.subplots(2, len(fields) + 1, figsize=(4.2 * (len(fields) + 1), 8))
    for col, f in enumerate(fields + [None]):
        runs = f["runs"] if f else acc["scene"]["runs"]
        title = f["field"] if f else "teapot (normalised)"
        for row, key in enumerate(("endpoint", "image")):
            ax = axes[row][col]
            if key == "endpoint" and f is None:
                ax.axis("off")
                ax.text(0.05, 0.5, "no exact flow map\nfor the tornado:\nimage error only",
                        transform=ax.transAxes)
                continue
            for m in ("Euler", "RK2", "RK4"):
                rs = [r for r in runs if r["method"] == m]
                t = [r["lic_ms"] for r in rs]
                e = [max(1e-13, r[key]["mean"]) for r in rs]
                ax.loglog(t, e, marker=MARK[m], label=m)
                for r, x, y in zip(rs, t, e):
                    ax.annotate("%g" % r["step"], (x, y), fontsize=6, xytext=(2, 2),
                                textcoords="offset points")
            pts = [(r["lic_ms"], r[key]["mean"]) for r in runs]
            front = sorted((pts[i] for i in pareto(pts)), key=lambda p: p[0])
            ax.loglog([p[0] for p in front], [max(1e-13, p[1]) for p in front], "k--", lw=0.8,
                      label="Pareto front")
            ax.set_title(title, fontsize=9)
            ax.set_xlabel("LIC stage (ms, llvmpipe, 1 thread)")
            ax.set_ylabel("GPU end-point error (px, mean)" if key == "endpoint"
                          else "image error (1/255, mean)")
            ax.grid(True, which="both", lw=0.3)
            ax.legend(fontsize=7)
    fig.suptitle("Error against LIC-stage time (labels: step size h)")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "accuracy_pareto.png"), dpi=90)
    plt.close(fig)

    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for s in acc["decomposition"]["scenes"]:
        sc = [r["scale"] for r in s["runs"]]
        ax[0].semilogy(sc, [max(1e-3, r["image"]["worst_band"]) for r in s["runs"]], "o-",
                       label=scene_label(s) + ": worst 8-row band")
        ax[0].semilogy(sc, [max(1e-3, r["image"]["max"]) for r in s["runs"]], "s:",
                       label=scene_label(s) + ": max")
        ax[1].plot(sc, [100.0 * r["extra_rows"] / s["height"] for r in s["runs"]], "o-",
                   label=scene_label(s))
    ax[0].axhline(0.25, color="k", lw=0.6, ls="--")
    ax[0].set_xlabel("BufferZoneScale")
    ax[0].set_ylabel("difference from one rank (1/255)")
    ax[0].legend(fontsize=7)
    ax[1].set_xlabel("BufferZoneScale")
    ax[1].set_ylabel("extra rows projected (% of the image), 4 stripes")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "decomposition.png"), dpi=90)
    plt.close(fig)

    if summary.get("pixel_factor") or summary.get("damping"):
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        pf = summary.get("pixel_factor", {})
        fs = sorted(pf)
        ax[0].plot(fs, [pf[f]["efficiency"] for f in fs], "o-", label="balance efficiency")
        ax0 = ax[0].twinx()
        ax0.plot(fs, [pf[f]["count_ms"] for f in fs], "s--", color="C1", label="root's count (ms)")
        ax[0].set_xlabel("pixel count at 1/F of the viewport")
        ax[0].set_ylabel("balance efficiency")
        ax[0].set_ylim(0.8, 1.0)
        ax0.set_ylabel("count (ms)")
        ax0.set_ylim(0, None)
        ax[0].legend(loc="lower left", fontsize=7)
        ax0.legend(loc="lower right", fontsize=7)
        dm = summary.get("damping", {})
        ds = sorted(dm, key=float)
        ax[1].plot([float(x) for x in ds], [dm[x]["convergence_efficiency"] for x in ds], "o-",
                   label="frames 1-5 (from static)")
        ax[1].plot([float(x) for x in ds], [dm[x]["steady"]["efficiency"] for x in ds], "s-",
                   label="frames 6..")
        ax[1].set_xlabel("TimeBalanceDamping")
        ax[1].set_ylabel("balance efficiency")
        ax[1].set_ylim(0.5, 1.0)
        ax[1].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(d, "balancing.png"), dpi=90)
        plt.close(fig)


def modes_table(acc, lines, summary):
    if "modes" not in acc:
        return
    lines.append("### Modes against the still frame (400x400, the pass's defaults: 40 steps of "
                 "0.25 px, enhanced LIC; one thread)\n")
    lines.append("| scene | mode | share of the steps | LIC stage ms (x still) | against the still "
                 "frame: mean / p99.9 /255 | against the still single pass: mean /255 |")
    lines.append("|---|---|---|---|---|---|")
    summary["modes"] = []
    for s in acc["modes"]["scenes"]:
        for r in s["runs"]:
            single = r["vs_single_pass"]
            lines.append("| %s | %s | %.2f | %.1f (%.2fx) | %.2f / %.0f | %s |" % (
                s["scene"], r["mode"], r["fraction"], r["lic_ms"], r["lic_ms"] / s["still_lic_ms"],
                r["vs_still"]["mean"],
                r["vs_still"]["p999"], "%.2f" % single["mean"] if single else ""))
            summary["modes"].append(dict(scene=s["scene"], **r))
    lines.append("")


def main():
    d = sys.argv[1]
    with open(os.path.join(d, "accuracy.json")) as f:
        acc = json.load(f)
    lines, summary = [], {}
    integration_tables(acc, lines, summary)
    decomposition_table(acc, lines, summary)
    modes_table(acc, lines, summary)
    docs = load_balance(d)
    balancing_tables(docs, lines, summary)
    text = "\n".join(lines)
    with open(os.path.join(d, "table.md"), "w") as f:
        f.write(text + "\n")
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    plots(d, acc, summary)
    print(text)


if __name__ == "__main__":
    main()
