"""The checks of a run of ParaView's Python miniapp with the Catalyst script catalyst_wavelet_lic.py
(the tests psl.pv.catalyst.miniapp.*; run by miniapp_run.sh after the miniapp, with pvpython).

    pvpython miniapp_check.py OUTDIR --steps N --ranks R [--reference DIR1] [--bad-array NAME]
                              [--tolerance T]

OUTDIR holds the run's extracts (lic_STEP.png, surface_STEP.png), its log (miniapp.log, stdout
and stderr of every rank) and exit status (miniapp.rc). Checks:
  - the miniapp exited 0 and ran to its last step ("timestep: N/N" in the log), and every rank
    reached catalyst_finalize;
  - a PNG per step from each view (lic_STEP.png and surface_STEP.png, STEP = 0..N-1), the same
    size, the surface covering at least 10% of the image;
  - without --bad-array: the LIC is there in every step's image: its mean neighbour contrast
    (mean |grey difference| of adjacent surface pixels) at least 4/255 and 3 times the Surface
    representation's, and its mean difference from the Surface representation's image of the same
    step and colouring at least 10/255;
  - with --reference DIR1 (the 1-rank run): every pixel of each step's LIC image within T/255
    (default 1) of the 1-rank image of that step, and the same for the Surface images (the
    scene's own rank independence);
  - with --bad-array NAME (the LIC's vectors array is one the data lacks): every rank's own
    warning names the missing array (each rank's "LastWarning" line in the log, which lists every
    rank's warning), the root's vtkWarning in the log names every rank, and every step's LIC image
    is a plain surface: within 2/255 of the Surface representation's image on 99% of the pixels,
    its neighbour contrast no more than 1.5 times the Surface's.
Prints every number; writes OUTDIR/miniapp.ok only if every check passes.
"""
import argparse
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "Python"))
import numpy as np  # noqa: E402

import psl_image_compare as pic  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("outdir")
ap.add_argument("--steps", type=int, required=True)
ap.add_argument("--ranks", type=int, required=True)
ap.add_argument("--reference")
ap.add_argument("--bad-array")
ap.add_argument("--tolerance", type=int, default=1)
args = ap.parse_args()

results = []  # (name, ok, text)


def result(name, ok, text=""):
    results.append((name, bool(ok), text))
    return ok


def png(folder, kind, step):
    return os.path.join(folder, "%s_%06d.png" % (kind, step))


log_path = os.path.join(args.outdir, "miniapp.log")
log = open(log_path, errors="replace").read() if os.path.exists(log_path) else ""
rc_path = os.path.join(args.outdir, "miniapp.rc")
rc = open(rc_path).read().strip() if os.path.exists(rc_path) else "(none)"
result("the miniapp exited 0", rc == "0", "exit status %s" % rc)
last = "timestep: %d/%d" % (args.steps, args.steps)
result("the miniapp ran to its last step", last in log, "'%s' %s in the log"
       % (last, "found" if last in log else "not found"))
finalized = sorted(int(r) for r in re.findall(r"catalyst_wavelet_lic: rank (\d+) finalize", log))
result("every rank reached catalyst_finalize", finalized == list(range(args.ranks)),
       "ranks %s of %d" % (finalized, args.ranks))

images = {}
for step in range(args.steps):
    for kind in ("lic", "surface"):
        path = png(args.outdir, kind, step)
        if os.path.exists(path):
            images[(kind, step)] = pic.read_png(path)
missing = [os.path.basename(png(args.outdir, k, s)) for s in range(args.steps)
           for k in ("lic", "surface") if (k, s) not in images]
result("a PNG per step from each view", not missing,
       "%d of %d%s" % (len(images), 2 * args.steps, (", missing " + " ".join(missing)) if missing else ""))

for step in range(args.steps):
    lic, surf = images.get(("lic", step)), images.get(("surface", step))
    if lic is None or surf is None:
        continue
    if lic.shape != surf.shape:
        result("step %d: the LIC and Surface images have one size" % step, False,
               "%s against %s" % (lic.shape, surf.shape))
        continue
    covered = float((lic.max(axis=2) > 0).mean())
    result("step %d: the surface covers the image" % step, covered >= 0.1,
           "%.1f%% of %dx%d" % (100 * covered, lic.shape[1], lic.shape[0]))
    c_lic, c_surf = pic.neighbour_contrast(lic), pic.neighbour_contrast(surf)
    st = pic.compare(lic, surf)
    if args.bad_array:
        w2 = pic.within(lic, surf, tol=2)
        result("step %d: drawn without LIC (as the Surface representation)" % step,
               w2 >= 0.99 and c_lic <= 1.5 * c_surf,
               "%.2f%% within 2/255 of Surface, max %d/255, mean %.2f/255; neighbour contrast "
               "%.2f against Surface %.2f" % (100 * w2, st["max"], st["mean"], c_lic, c_surf))
    else:
        result("step %d: LIC streaks (neighbour contrast)" % step,
               c_lic >= 4 and c_lic >= 3 * c_surf,
               "%.2f/255, Surface representation %.2f/255" % (c_lic, c_surf))
        result("step %d: the LIC image differs from the Surface representation's" % step,
               st["mean"] >= 10, "mean %.2f/255, max %d/255, %.2f%% within 1/255"
               % (st["mean"], st["max"], 100 * st["within1"]))

if args.reference:
    for kind in ("lic", "surface"):
        for step in range(args.steps):
            ref_path = png(args.reference, kind, step)
            img = images.get((kind, step))
            if img is None or not os.path.exists(ref_path):
                result("step %d: %s image against the 1-rank run" % (step, kind), False,
                       "missing %s" % (ref_path if img is not None else "this run's image"))
                continue
            ref = pic.read_png(ref_path)
            if ref.shape != img.shape:
                result("step %d: %s image against the 1-rank run" % (step, kind), False,
                       "size %s against %s" % (img.shape, ref.shape))
                continue
            d = np.abs(img - ref).max(axis=2)
            st = pic.compare(img, ref)
            where = ""
            if d.max() > args.tolerance:
                ys, xs = np.nonzero(d > args.tolerance)
                # rows from the top of the image (read_png keeps VTK's bottom-up rows)
                where = ", beyond: columns %d..%d, rows %d..%d from the top" % (
                    xs.min(), xs.max(), img.shape[0] - 1 - ys.max(), img.shape[0] - 1 - ys.min())
            result("step %d: %s image within %d/255 of the 1-rank run" % (step, kind, args.tolerance),
                   d.max() <= args.tolerance,
                   "max %d/255, %d pixel(s) beyond %d/255, %.3f%% of the covered within 1/255, "
                   "worst 8-row band %.3f/255%s" % (d.max(), int((d > args.tolerance).sum()),
                                                    args.tolerance, 100 * st.get("within1", 0),
                                                    st.get("band", 0), where))

if args.bad_array:
    said = "it has no point array '%s'" % args.bad_array
    # each rank's own line: "catalyst_wavelet_lic: rank R step S ...: LastWarning: ..." (the
    # representation's warning, every rank's, as that rank knows it)
    own = {}
    for r, text in re.findall(r"catalyst_wavelet_lic: rank (\d+) (?:step \d+|finalize)[^:]*: "
                              r"LastWarning: (.*)", log):
        own.setdefault(int(r), []).append(text)
    warned = sorted(r for r, texts in own.items()
                    if any(said in t and ("rank %d:" % r in t or args.ranks == 1) for t in texts))
    result("every rank's own warning names '%s'" % args.bad_array,
           warned == list(range(args.ranks)), "ranks %s of %d" % (warned, args.ranks))
    # the root's vtkWarningMacro output (ParaView shows the satellites' log output only on
    # the root's stderr): one line per rank there
    printed = re.findall(r"vtkParallelSurfaceLICPass[^\n]*" + re.escape(said), log)
    # (its lines, not this script's "catalyst_wavelet_lic:" lines, which quote the warning too)
    warning_lines = "\n".join(l for l in log.splitlines() if "catalyst_wavelet_lic:" not in l)
    ranks_printed = sorted(set(int(r) for r in re.findall(
        r"rank (\d+): Surface LIC skipped[^\n]*" + re.escape(said), warning_lines)))
    ok = bool(printed) and (ranks_printed == list(range(args.ranks)) or args.ranks == 1)
    result("the warning in the log (vtkWarning) for every rank", ok,
           "%d vtkWarning(s) naming it, ranks named %s" % (len(printed), ranks_printed))

pic.report_results(results, os.path.join(args.outdir, "miniapp.ok"),
                   " (%s, %d rank(s), %d steps)" % (args.outdir, args.ranks, args.steps))
