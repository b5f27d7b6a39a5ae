#!/usr/bin/python3
"""Cost growth: the report of scripts/bench growth.

Usage: growth_report.py DIR   (reads DIR/rep*/np<N>_<W>x<H>_z<Z>.json; writes DIR/summary.json,
                              DIR/table.md, DIR/growth.png; prints the tables)

Every number is the modelled frame time of stripes_report (per-rank CPU times of every stage,
the root's count and assembly, the bytes sent to the root over 800 MB/s), median over a run's
frames, then over the repetitions.

Model beyond the measured rank counts (per viewport), fitted to the runs at 2..8 ranks:
  frame(N) = count + work(N) + assembly(N) + bytes(N) / 800 MB/s, with
  work(N)     = a + b / N   the slowest rank's stages: b the work that divides among the ranks
                            (the LIC and shading of its rows), a what every rank pays whatever its
                            share (buffer-zone rows, the draw of the whole surface, the noise, the
                            read-back's fixed part);
  assembly(N) = c + d N     the root's decode and composite: a part per stripe;
  bytes(N)    = e + f / N   the stripes sent to the root: (N - 1) / N of the image, compressed;
  count                     the root's pixel count (the mean over the runs; it does not depend
                            on N).
Assumptions: one rank per host (the CPU times stand for a core each; measured on 2 shared cores),
the root's link the only bottleneck, every stripe at least as high as its buffer zones allow
(the balancer's minimum), and nothing else growing with N (collectives' latency is left out).
"""
import glob
import json
import os
import re
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from stripes_report import IB, frame_model  # noqa: E402

NAME = re.compile(r"np(\d+)_(\d+)x(\d+)_z([0-9.]+)\.json$")
MODEL_RANKS = [1, 2, 4, 8, 16, 32, 64]


def parts(fr, n):
    pr = fr["per_rank"]
    t, nbytes = frame_model(fr, n, IB)
    if n == 1:
        return {"frame": t, "count": 0.0, "work": t, "assembly": 0.0, "bytes": 0.0}
    work = []
    for i, r in enumerate(pr):
        w = r.get("noise", 0) + r["projection"] + r.get("colors", 0) + r["lic"] + r["shade"]
        w += r["delegate"] if i == 0 else r["readback"] + r["encode"]
        work.append(w)
    return {"frame": t, "count": pr[0]["count"], "work": max(work),
            "assembly": pr[0]["decode"] + pr[0]["composite"], "bytes": nbytes}


def run_of(path):
    with open(path) as f:
        doc = json.load(f)
    n, w, h, z = NAME.search(path).groups()
    frames = doc["modes"]["pixel"]
    p = [parts(fr, doc["ranks"]) for fr in frames]
    row = {k: statistics.median(x[k] for x in p) for k in p[0]}
    row.update({"ranks": int(n), "width": int(w), "height": int(h), "zoom": float(z),
                "pixels": int(w) * int(h),
                "covered_pixels": doc["modes"].get("pixel_seam", {}).get("covered_pixels", 0),
                "wall": statistics.median(fr["wall"] for fr in frames)})
    return row


def fit(xs, ys):
    """Least squares y = p + q x."""
    mx, my = statistics.mean(xs), statistics.mean(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    q = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else 0.0
    return my - q * mx, q


def rank_model(rows, w, h):
    pts = sorted((r for r in rows if r["width"] == w and r["height"] == h and r["zoom"] == 1),
                 key=lambda r: r["ranks"])
    multi = [r for r in pts if r["ranks"] >= 2]
    one = [r for r in pts if r["ranks"] == 1]
    if len(multi) < 3 or not one:
        return None
    a, b = fit([1.0 / r["ranks"] for r in multi], [r["work"] for r in multi])
    c, d = fit([r["ranks"] for r in multi], [r["assembly"] for r in multi])
    e, f = fit([1.0 / r["ranks"] for r in multi], [r["bytes"] for r in multi])
    count = statistics.mean(r["count"] for r in multi)

    def frame(n):
        return count + a + b / n + c + d * n + (e + f / n) / IB

    t1 = one[0]["frame"]
    return {"width": w, "height": h, "one_rank_s": t1,
            "coefficients": {"count": count, "work_fixed_a": a, "work_shared_b": b,
                             "assembly_c": c, "assembly_per_rank_d": d, "bytes_e": e,
                             "bytes_f": f},
            "measured": [{"ranks": r["ranks"], "frame_s": r["frame"],
                          "fitted_s": frame(r["ranks"]) if r["ranks"] > 1 else t1,
                          "speedup": t1 / r["frame"]} for r in pts],
            "modelled": [{"ranks": n, "frame_s": frame(n) if n > 1 else t1,
                          "speedup": t1 / (frame(n) if n > 1 else t1)} for n in MODEL_RANKS]}


def plot(out, rows, models):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plot")
        return
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.4))
    for n, c in [(1, "tab:blue"), (8, "tab:orange")]:
        zs = sorted((r for r in rows if r["ranks"] == n and r["width"] == 800 and r["height"] == 800),
                    key=lambda r: r["covered_pixels"])
        vs = sorted((r for r in rows if r["ranks"] == n and r["zoom"] == 1),
                    key=lambda r: r["pixels"])
        ax[0].plot([r["covered_pixels"] / 1e3 for r in zs], [1e3 * r["frame"] for r in zs], "o-",
                   color=c, label="%d rank(s), 800x800, camera zoom 0.5-2.8" % n)
        ax[0].plot([r["covered_pixels"] / 1e3 for r in vs], [1e3 * r["frame"] for r in vs], "s--",
                   color=c, alpha=0.6, label="%d rank(s), viewport 400x400-3840x2160" % n)
        ax[1].plot([r["pixels"] / 1e6 for r in vs], [1e3 * r["frame"] for r in vs], "o-", color=c,
                   label="%d rank(s)" % n)
        for r in vs:
            ax[1].annotate("%dx%d" % (r["width"], r["height"]), (r["pixels"] / 1e6, 1e3 * r["frame"]),
                           fontsize=6)
    ax[0].set_xlabel("covered pixels (thousands)")
    ax[0].set_ylabel("modelled frame (ms)")
    ax[0].set_title("Frame time against covered pixels")
    ax[1].set_xlabel("viewport (megapixels)")
    ax[1].set_ylabel("modelled frame (ms)")
    ax[1].set_title("Frame time against viewport size (teapot, zoom 1)")
    for m, c in zip(models, ["tab:green", "tab:red"]):
        ms = m["measured"]
        ax[2].plot([p["ranks"] for p in ms], [1e3 * p["frame_s"] for p in ms], "o", color=c,
                   label="%dx%d measured" % (m["width"], m["height"]))
        ns = list(range(1, 65))
        co = m["coefficients"]
        fr = [m["one_rank_s"]] + [co["count"] + co["work_fixed_a"] + co["work_shared_b"] / n +
                                  co["assembly_c"] + co["assembly_per_rank_d"] * n +
                                  (co["bytes_e"] + co["bytes_f"] / n) / IB for n in ns[1:]]
        ax[2].plot(ns, [1e3 * t for t in fr], "-", color=c, alpha=0.7,
                   label="%dx%d model (fitted to 2-8 ranks)" % (m["width"], m["height"]))
        ax[2].plot(ns, [1e3 * m["one_rank_s"] / n for n in ns], ":", color=c, alpha=0.5,
                   label="%dx%d ideal" % (m["width"], m["height"]))
    ax[2].set_xscale("log", base=2)
    ax[2].set_yscale("log")
    ax[2].set_xlabel("ranks")
    ax[2].set_ylabel("modelled frame (ms)")
    ax[2].set_title("Frame time against ranks (model to 64)")
    for a in ax:
        a.grid(alpha=0.3, which="both")
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "growth.png"), dpi=100)
    print("plot:", os.path.join(out, "growth.png"))


def main():
    out = sys.argv[1]
    reps = sorted(glob.glob(os.path.join(out, "rep*"))) or [out]
    per = {}
    for d in reps:
        for p in glob.glob(os.path.join(d, "np*_*x*_z*.json")):
            r = run_of(p)
            per.setdefault((r["ranks"], r["width"], r["height"], r["zoom"]), []).append(r)
    rows = []
    for key, rs in sorted(per.items()):
        row = dict(rs[0])
        for k in ["frame", "count", "work", "assembly", "bytes", "wall", "covered_pixels"]:
            row[k] = statistics.median(r[k] for r in rs)
        row["repetitions"] = len(rs)
        rows.append(row)
    models = [m for m in (rank_model(rows, 800, 800), rank_model(rows, 1920, 1080)) if m]
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump({"interconnect_bytes_per_s": IB, "runs": rows, "rank_models": models}, f,
                  indent=1)
    lines = ["| ranks | viewport | zoom | covered pixels | modelled frame (ms) | us per covered px "
             "| slowest rank's work (ms) | root assembly (ms) | KB sent |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %d | %dx%d | %g | %d | %.1f | %.3f | %.1f | %.2f | %.0f |" % (
            r["ranks"], r["width"], r["height"], r["zoom"], r["covered_pixels"], 1e3 * r["frame"],
            1e6 * r["frame"] / max(1, r["covered_pixels"]), 1e3 * r["work"], 1e3 * r["assembly"],
            r["bytes"] / 1e3))
    for m in models:
        lines += ["", "%dx%d: frame time (ms) and speedup against ranks; model fitted to 2-8 ranks"
                  % (m["width"], m["height"]), "",
                  "| ranks | measured | fitted | modelled | speedup |", "|---|---|---|---|---|"]
        meas = {p["ranks"]: p for p in m["measured"]}
        for n in sorted(set(meas) | set(MODEL_RANKS)):
            mod = next((p for p in m["modelled"] if p["ranks"] == n), None)
            lines.append("| %d | %s | %s | %s | %.2f |" % (
                n, "%.1f" % (1e3 * meas[n]["frame_s"]) if n in meas else "",
                "%.1f" % (1e3 * meas[n]["fitted_s"]) if n in meas else "",
                "%.1f" % (1e3 * mod["frame_s"]) if mod else "",
                meas[n]["speedup"] if n in meas else mod["speedup"]))
        co = m["coefficients"]
        lines.append("\ncoefficients (ms): count %.2f, work %.2f + %.1f / N, assembly %.2f + %.3f N, "
                     "bytes %.0f + %.0f / N" % (1e3 * co["count"], 1e3 * co["work_fixed_a"],
                                                1e3 * co["work_shared_b"], 1e3 * co["assembly_c"],
                                                1e3 * co["assembly_per_rank_d"], co["bytes_e"],
                                                co["bytes_f"]))
    table = "\n".join(lines)
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(table + "\n")
    print(table)
    plot(out, rows, models)


if __name__ == "__main__":
    main()
