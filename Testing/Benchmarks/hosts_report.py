#!/usr/bin/python3
"""Ranks on simulated hosts: the report of scripts/bench hosts.

Usage: hosts_report.py DIR --ranks N [--check]
Reads DIR/np1.json (one rank, the speedups' baseline), DIR/link<G>/np<N>.json (psl_bench_stripes
with --link-replay over a G Gbit/s link), DIR/link<G>/tests.txt ("name exit-code seconds") and
DIR/link<G>/root_rx_bytes.txt; writes DIR/summary.json, DIR/table.md and DIR/transfer.png, and
prints the tables.

Per link: the measured transfer of a frame is its link replay (the frame's stripe bytes sent to
the root again, timed alone: first send to last arrival); the modelled transfer is those bytes /
the link rate (G * 1e9 / 8 bytes a second). Both are medians over every frame of every balancing
mode. The link's latency is the same replay with one byte a sender (its median); the check's
model is latency + bytes / rate (at 10 Gbit/s on some machines the fixed cost of a frame's
transfer is a third of it; the ratio against bytes / rate alone is reported beside it). The
modelled frame with the measured link is stripes_report's modelled frame with the measured
transfer in place of bytes / 800 MB/s.
--check: exit 1 unless every test passed and every link's measured transfer is within 25% of
latency + bytes / rate.
"""
import glob
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from stripes_report import IB, MODES, frame_model  # noqa: E402

TOLERANCE = 0.25


def load(path):
    with open(path) as f:
        return json.load(f)


def baseline(doc):
    return statistics.mean(frame_model(fr, 1, IB)[0] for m in MODES for fr in doc["modes"].get(m, []))


def frames_of(doc):
    return [fr for m in MODES for fr in doc["modes"].get(m, [])]


def measured_frame(fr, ranks):
    t_ib, nbytes = frame_model(fr, ranks, IB)
    return t_ib - nbytes / IB + fr["link_s"]


def speedups(doc, base, rate):
    """Per mode: speedup with the 800 MB/s model, with bytes / link rate, with the measured link."""
    out = {}
    n = doc["ranks"]
    for m in MODES:
        frames = doc["modes"].get(m)
        if not frames:
            continue
        out[m] = {
            "model_ib": base / statistics.mean(frame_model(fr, n, IB)[0] for fr in frames),
            "model_link": base / statistics.mean(frame_model(fr, n, rate)[0] for fr in frames),
            "measured_link": base / statistics.mean(measured_frame(fr, n) for fr in frames),
        }
    return out


def tests_of(d):
    tests = {}
    with open(os.path.join(d, "tests.txt")) as f:
        for line in f:
            name, rc, secs = line.split()
            tests[name] = {"passed": rc == "0", "exit_code": int(rc), "seconds": float(secs)}
    return tests


def link_entry(out, d, ranks, base):
    gbit = float(os.path.basename(d)[len("link"):])
    rate = gbit * 1e9 / 8
    doc = load(os.path.join(d, "np%d.json" % ranks))
    frames = frames_of(doc)
    measured = [1e3 * fr["link_s"] for fr in frames]
    modelled = [1e3 * fr["link_bytes"] / rate for fr in frames]
    ratio = statistics.median(a / b for a, b in zip(measured, modelled) if b > 0)
    latency = [1e3 * fr.get("link_latency_s", 0.0) for fr in frames]
    ratio_lat = statistics.median(a / (b + c) for a, b, c in zip(measured, modelled, latency)
                                  if b + c > 0)
    tests = tests_of(d)
    rx = None
    rx_path = os.path.join(d, "root_rx_bytes.txt")
    if os.path.exists(rx_path):
        with open(rx_path) as f:
            rx = int(f.read())
    with open(os.path.join(d, "qdisc.txt")) as f:
        qdisc = f.read().strip()
    sent = sum(fr["link_bytes"] for fr in frames)
    return {
        "gbit": gbit, "ranks": ranks, "frames": len(frames),
        "measured_transfer_ms": statistics.median(measured),
        "modelled_transfer_ms": statistics.median(modelled),
        "measured_over_modelled": ratio,
        "latency_ms": statistics.median(latency),
        "measured_over_latency_plus_modelled": ratio_lat,
        "within_25_percent_of_bytes_over_rate": abs(ratio - 1) <= TOLERANCE,
        "within_25_percent": abs(ratio_lat - 1) <= TOLERANCE,
        "bytes_per_frame": statistics.median(fr["link_bytes"] for fr in frames),
        "tests_passed": all(t["passed"] for t in tests.values()) and len(tests) > 0,
        "tests": tests,
        # the root link carried each frame's gather, its replay and the rest (rank reports)
        "root_link_rx_bytes": rx, "replayed_bytes": sent,
        "qdisc": qdisc,
        "speedup": speedups(doc, base, rate),
        "per_frame_measured_ms": measured, "per_frame_modelled_ms": modelled,
    }


def table_column(out, links, base):
    """Table 2.1 over the first link at every rank count that ran there."""
    if not links:
        return []
    g = links[0]["gbit"]
    d = os.path.join(out, "link%g" % g)
    rows = []
    for p in sorted(glob.glob(os.path.join(d, "np*.json")),
                    key=lambda p: int(os.path.basename(p)[2:-5])):
        doc = load(p)
        frames = frames_of(doc)
        rate = g * 1e9 / 8
        ratio = {}
        for m in MODES:
            fm = doc["modes"].get(m, [])
            if fm:
                ratio[m] = statistics.median(fr["link_s"] * rate / fr["link_bytes"]
                                             for fr in fm if fr["link_bytes"] > 0)
        rows.append({
            "ranks": doc["ranks"], "gbit": g, "speedup": speedups(doc, base, rate),
            "frames_per_mode": len(doc["modes"].get("pixel", [])),
            "measured_over_modelled": ratio,
            "measured_transfer_ms": statistics.median(1e3 * fr["link_s"] for fr in frames),
            "modelled_transfer_ms": statistics.median(1e3 * fr["link_bytes"] / rate
                                                      for fr in frames)})
    return rows


def plot(out, links):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plot")
        return
    fig, ax = plt.subplots(figsize=(6, 4.2))
    top = 0
    for l, c in zip(links, ["tab:blue", "tab:orange", "tab:green", "tab:red"]):
        ax.plot(l["per_frame_modelled_ms"], l["per_frame_measured_ms"], ".", color=c, alpha=0.6,
                label="%g Gbit/s: median %.3f ms measured, %.3f modelled" % (
                    l["gbit"], l["measured_transfer_ms"], l["modelled_transfer_ms"]))
        top = max(top, max(l["per_frame_measured_ms"]), max(l["per_frame_modelled_ms"]))
    ax.plot([0, top], [0, top], "k:", label="measured = bytes / link rate")
    ax.plot([0, top], [0, 1.25 * top], color="gray", lw=0.5, label="+-25%")
    ax.plot([0, top], [0, 0.75 * top], color="gray", lw=0.5)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("modelled transfer per frame (ms): bytes / link rate")
    ax.set_ylabel("measured transfer per frame (ms)")
    ax.set_title("Stripe transfer across network namespaces, %d ranks" % links[0]["ranks"])
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "transfer.png"), dpi=110)
    print("plot:", os.path.join(out, "transfer.png"))


def main():
    out = sys.argv[1]
    ranks = int(sys.argv[sys.argv.index("--ranks") + 1])
    check = "--check" in sys.argv
    base = baseline(load(os.path.join(out, "np1.json")))
    dirs = sorted(glob.glob(os.path.join(out, "link*")), key=lambda d: float(d.split("link")[-1]))
    links = [link_entry(out, d, ranks, base) for d in dirs]
    column = table_column(out, links, base)
    summary = {"ranks": ranks, "one_rank_model_frame_s": base, "tolerance": TOLERANCE,
               "links": links, "table_2_1_measured_link": column}
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    lines = ["| link | ranks | measured transfer/frame (ms) | bytes / link rate (ms) | ratio "
             "| latency (ms) | ratio to latency + bytes / rate "
             "| KB/frame | tests across the namespaces | speedup pixel / time / static: measured link "
             "(800 MB/s model) |", "|---|---|---|---|---|---|---|---|---|---|"]
    for l in links:
        sp = l["speedup"]
        lines.append("| %g Gbit/s | %d | %.3f | %.3f | %.2f | %.3f | %.2f | %.0f | %s | %s |" % (
            l["gbit"], l["ranks"], l["measured_transfer_ms"], l["modelled_transfer_ms"],
            l["measured_over_modelled"], l["latency_ms"], l["measured_over_latency_plus_modelled"],
            l["bytes_per_frame"] / 1e3,
            ", ".join("%s %s" % (k, "pass" if t["passed"] else "FAIL")
                      for k, t in l["tests"].items()),
            " / ".join("%.2f (%.2f)" % (sp[m]["measured_link"], sp[m]["model_ib"])
                       for m in ["pixel", "time", "static"] if m in sp)))
    if column:
        lines += ["", "| ranks | link | measured transfer (ms) | modelled (ms) | speedup static "
                  "| time | pixel (measured link) |", "|---|---|---|---|---|---|---|"]
        for r in column:
            sp = r["speedup"]
            lines.append("| %d | %g Gbit/s | %.3f | %.3f | %s |" % (
                r["ranks"], r["gbit"], r["measured_transfer_ms"], r["modelled_transfer_ms"],
                " | ".join("%.2f" % sp[m]["measured_link"] for m in MODES if m in sp)))
    table = "\n".join(lines)
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(table + "\n")
    print(table)
    plot(out, links)
    if check:
        bad = [l for l in links if not (l["tests_passed"] and l["within_25_percent"])]
        for l in bad:
            print("CHECK FAILED: %g Gbit/s: tests passed %s, measured / (latency + bytes / rate) "
                  "%.2f (against bytes / rate alone %.2f)" % (
                      l["gbit"], l["tests_passed"], l["measured_over_latency_plus_modelled"],
                      l["measured_over_modelled"]))
        if bad or not links:
            sys.exit(1)
        print("check: every test passed and every link within 25% of the model")


if __name__ == "__main__":
    main()
