#!/usr/bin/python3
"""Report of scripts/bench paraview: DIR/np<N>_<ours|builtin>.json and DIR/np<N>_<ours|builtin>.png from
pv_compare_builtin.py at 1 and 2 ranks. Per rank count and representation: the median frame time,
the speedup of ours over the built-in at the same rank count, and the difference of the start view
from the same representation's 1-rank image in the same session (the whole surface on one rank)
and from the separate 1-rank run (fraction of covered pixels within 1/255, max, worst
8-row band mean, in 1/255; covered = not background in either image). Writes DIR/summary.json,
DIR/table.md and DIR/ours_vs_builtin.png (the 1-rank start views side by side: the README's
figure), prints the table."""
import json
import os
import statistics
import sys

import numpy as np
from PIL import Image


def read(path):
    return np.asarray(Image.open(path).convert("RGB")).astype(np.int32)


def diff(a, b):
    covered = (a.max(axis=2) > 0) | (b.max(axis=2) > 0)
    d = np.abs(a - b).max(axis=2)
    worst = 0.0
    for y in range(0, d.shape[0], 8):
        c = covered[y:y + 8]
        if c.sum():
            worst = max(worst, float(d[y:y + 8][c].mean()))
    return {"within1": float((d[covered] <= 1).mean()), "max": int(d[covered].max()),
            "band": worst}


def main():
    out = sys.argv[1]
    rows = []
    docs = {}
    for n in (1, 2):
        times = {}
        for name in ("ours", "ours_replicated", "builtin"):
            p = os.path.join(out, "np%d_%s.json" % (n, name))
            if os.path.exists(p):
                times.update(json.load(open(p))["times"])
        if "ours" in times and "builtin" in times:
            docs[n] = {"times": times}
    for n, d in sorted(docs.items()):
        med = {k: statistics.median(v) for k, v in d["times"].items()}
        for name in ("ours", "ours_replicated", "builtin"):
            if name not in med:
                continue
            r = {"ranks": n, "representation": name, "frame_ms": 1e3 * med[name],
                 "speedup_vs_builtin": med["builtin"] / med[name]}
            if n > 1:
                img = read(os.path.join(out, "np%d_%s.png" % (n, name)))
                r.update(diff(img, read(os.path.join(out, "np%d_%s_onerank.png" % (n, name)))))
                if 1 in docs:
                    sep = diff(img, read(os.path.join(out, "np1_%s.png" % name.split("_")[0])))
                    r.update({"separate_" + k: v for k, v in sep.items()})
            rows.append(r)
    json.dump(rows, open(os.path.join(out, "summary.json"), "w"), indent=1)
    lines = ["| ranks | representation | frame (ms, median) | ours vs built-in | vs its 1-rank image, same session: within 1/255, max, worst 8-row band (1/255) | vs the separate 1-rank run: same |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        seam = ("%.4f%%, %d, %.3f" % (100 * r["within1"], r["max"], r["band"])
                if "within1" in r else "(reference)")
        sep = ("%.2f%%, %d, %.2f" % (100 * r["separate_within1"], r["separate_max"],
                                     r["separate_band"]) if "separate_within1" in r else "")
        lines.append("| %d | %s | %.0f | %s | %s | %s |" % (
            r["ranks"], {"ours": "Parallel Surface LIC (ours), Distributed",
                         "ours_replicated": "Parallel Surface LIC (ours), Replicated",
                         "builtin": "built-in Surface LIC"}[r["representation"]], r["frame_ms"],
            "%.2fx faster" % r["speedup_vs_builtin"] if r["representation"] != "builtin" else "",
            seam, sep))
    table = "\n".join(lines)
    open(os.path.join(out, "table.md"), "w").write(table + "\n")
    print(table)
    # the README's figure: ours (left) beside the built-in (right), the 1-rank start views
    pair = [os.path.join(out, "np1_%s.png" % name) for name in ("ours", "builtin")]
    if all(os.path.exists(p) for p in pair):
        side = np.concatenate([read(p) for p in pair], axis=1).astype(np.uint8)
        Image.fromarray(side).save(os.path.join(out, "ours_vs_builtin.png"))


if __name__ == "__main__":
    main()
