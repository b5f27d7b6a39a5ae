"""pvbatch test and measurement: ColorMode "Lightness" keeps the colour map readable under the LIC.

    [mpirun -np N] pvbatch [--symmetric] TestPVBatchLightness.py PLUGIN OUTDIR [REFERENCE_DIR]

A sphere coloured by a scalar (its Z coordinate through ParaView's default colour map) with a
swirling point vector field, 400x400, FXAA off. Rendered as "Surface", as the built-in "Surface
LIC" at its defaults (Blend, LICIntensity 0.8) and as ours in Blend, Multiply and Lightness at the
same LICIntensity. Per image, over the covered pixels: the CIELAB lightness mean and standard
deviation, the mean CIELAB chroma of 16x16-pixel block means and its distance from the Surface
image's (the mean over blocks of |chroma - Surface chroma|), and the local contrast (mean
|L* difference| of horizontal neighbours).
Checks: ours in Lightness within 5 chroma units of the Surface image, with at least the built-in
default's local contrast; with REFERENCE_DIR (a separate 1-rank run) the N-rank images of ours
within 1/255 (stripes bounds). Writes OUTDIR/lightness.json, the figure OUTDIR/lightness.png and,
if every check passes, OUTDIR/lightness.ok.
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403

import psl_image_compare as pic
import psl_pv_scene

plugin, outdir = sys.argv[1], sys.argv[2]
reference = sys.argv[3] if len(sys.argv) > 3 else None
root, ranks = psl_pv_scene.start(plugin, outdir)
GetSettingsProxy("RenderViewSettings").UseFXAA = 0
view = CreateView("RenderView")
disp = psl_pv_scene.build_sphere_scene(view)
lut = GetColorTransferFunction("height")
lut.AutomaticRescaleRangeMode = "Never"
lut.RescaleTransferFunction(-1.2, 1.2)

CASES = [("surface", "Surface", None), ("builtin_blend", "Surface LIC", "Blend"),
         ("builtin_multiply", "Surface LIC", "Multiply"), ("ours_blend", "Parallel Surface LIC", "Blend"),
         ("ours_multiply", "Parallel Surface LIC", "Multiply"),
         ("ours_lightness", "Parallel Surface LIC", "Lightness")]
paths = {}
for tag, rep, mode in CASES:
    disp.Representation = rep
    if rep == "Surface LIC":
        disp.ColorMode = mode
        disp.LICIntensity = 0.8
    elif rep == "Parallel Surface LIC":
        disp.PSLColorMode = mode
        disp.PSLLICIntensity = 0.8
    paths[tag] = psl_pv_scene.screenshot(view, outdir, tag)


def block_chroma(lab, cov, n=16):
    """Chroma of the mean a*, b* of each n x n block whose pixels are all covered."""
    h, w = cov.shape
    out = {}
    for y in range(0, h - n + 1, n):
        for x in range(0, w - n + 1, n):
            if cov[y:y + n, x:x + n].all():
                ab = lab[y:y + n, x:x + n, 1:].reshape(-1, 2).mean(axis=0)
                out[(y, x)] = float(np.hypot(ab[0], ab[1]))
    return out


if root:
    surface = pic.read_png(paths["surface"])
    cov = surface.max(axis=2) > 0
    base = block_chroma(pic.lab_image(surface), cov)
    stats = {}
    for tag, rep, mode in CASES:
        img = pic.read_png(paths[tag])
        lab = pic.lab_image(img)
        L = lab[..., 0]
        chroma = block_chroma(lab, cov)
        keys = [k for k in base if k in chroma]
        inner = cov[:, 1:] & cov[:, :-1]
        stats[tag] = {
            "representation": rep, "color_mode": mode,
            "lightness_mean": float(L[cov].mean()), "lightness_sd": float(L[cov].std()),
            "block_chroma_mean": float(np.mean([chroma[k] for k in keys])),
            "block_chroma_distance": float(np.mean([abs(chroma[k] - base[k]) for k in keys])),
            "local_contrast": float(np.abs(L[:, 1:] - L[:, :-1])[inner].mean()),
            "blocks": len(keys)}
    with open(os.path.join(outdir, "lightness.json"), "w") as f:
        json.dump({"ranks": ranks, "stats": stats}, f, indent=1)
    print("%-18s %9s %9s %12s %12s %9s" % ("image", "L* mean", "L* sd", "blk chroma",
                                         "dist Surface", "contrast"))
    for tag, s in stats.items():
        print("%-18s %9.1f %9.1f %12.1f %12.1f %9.2f" % (
            tag, s["lightness_mean"], s["lightness_sd"], s["block_chroma_mean"],
            s["block_chroma_distance"], s["local_contrast"]))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, len(CASES), figsize=(3 * len(CASES), 3.8))
        for ax, (tag, rep, mode) in zip(axes, CASES):
            ax.imshow(pic.read_png(paths[tag])[::-1].astype(np.uint8), origin="upper")
            s = stats[tag]
            ax.set_title("%s\n%s\nchroma dist %.1f, contrast %.1f" % (
                rep.replace("Parallel Surface LIC", "ours"), mode or "", s["block_chroma_distance"],
                s["local_contrast"]), fontsize=8)
            ax.axis("off")
        fig.tight_layout()
        fig.savefig(os.path.join(outdir, "lightness.png"), dpi=80)
    except ImportError:
        print("(matplotlib missing: no figure)")
    ours, builtin = stats["ours_lightness"], stats["builtin_blend"]
    results = [
        ("Lightness: block chroma within 5 units of the Surface image",
         ours["block_chroma_distance"] <= 5.0 and ours["blocks"] > 50,
         "%.2f (built-in Blend %.2f, ours Blend %.2f; %d blocks)" % (
             ours["block_chroma_distance"], builtin["block_chroma_distance"],
             stats["ours_blend"]["block_chroma_distance"], ours["blocks"])),
        ("Lightness: local contrast at least the built-in default's",
         ours["local_contrast"] >= builtin["local_contrast"],
         "%.2f against %.2f" % (ours["local_contrast"], builtin["local_contrast"]))]
    if reference:
        for tag in ("ours_blend", "ours_multiply", "ours_lightness"):
            st = pic.compare(pic.read_png(paths[tag]),
                             pic.read_png(os.path.join(reference, tag + ".png")))
            results.append(("%s: %d ranks against the 1-rank run" % (tag, ranks),
                            pic.stripes_bounds_ok(st), "%.6f within 1/255, max %s" % (
                                st.get("within1", 0), st.get("max"))))
    pic.report_results(results, os.path.join(outdir, "lightness.ok"), " (%d rank(s))" % ranks)
