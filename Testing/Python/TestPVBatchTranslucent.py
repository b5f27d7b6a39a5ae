"""pvbatch test: a LIC surface with an Opacity below 1 blends as the Surface representation's.

    [mpirun -np N] pvbatch [--symmetric] TestPVBatchTranslucent.py PLUGIN OUTDIR [REFERENCE_DIR]

The tests' teapot (the same surface on any number of ranks) at Opacity 0.4 with an opaque sphere
that cuts into it (Surface representation: geometry under and inside the translucent LIC
surface) and a translucent box (Opacity 0.5, Surface representation) in front of part of it.
With the view's depth peeling on (ParaView's default) and off, the teapot is rendered as
"Surface", as ours with LICIntensity 0 and as ours with the LIC:
- ours with LICIntensity 0 against the Surface representation: >= 99% of covered pixels within
  2/255 (the same blending of the same layers);
- with the LIC: the streaks show through the translucent layers (neighbour contrast over the
  teapot well above the LICIntensity 0 image's), the opaque sphere behind the teapot is still
  seen through it (its pixels differ from the image without the sphere), and the stage plan says
  the frame is a translucent one;
- Opacity 1 behind the translucent box: LICIntensity 0 against the Surface representation
  (>= 99% within 2/255; on several ranks this was the gap "translucent geometry in front of a
  LIC surface shows only partly");
- with REFERENCE_DIR (a separate 1-rank run): each image of ours at N ranks against its 1-rank
  image, no worse (within 0.2% of the covered pixels within 1/255) than the Surface
  representation's N-rank image against its 1-rank image in the same state: ParaView's IceT
  composites the ranks' translucent layers by depth, so its own translucent images depend on
  the rank count (measured: 56% of the covered pixels within 1/255 without depth peeling).
Writes OUTDIR/translucent.ok only if every check passes; OUTDIR/translucent.json the numbers
(the images' agreement and the median seconds of a still render: translucent and opaque frames,
depth peeling on and off, the Surface representation's), OUTDIR/translucent.png the figure.
"""
import json
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403

import psl_image_compare as pic
import psl_pv_scene

plugin, outdir = sys.argv[1], sys.argv[2]
reference = sys.argv[3] if len(sys.argv) > 3 else None
root, ranks = psl_pv_scene.start(plugin, outdir)

view = CreateView("RenderView")
view.UseFXAA = 0  # pixel-by-pixel comparisons (FXAA is the FXAA test's)
teapot, disp = psl_pv_scene.build_scene(view)
box = Box(Center=[-0.2, -2.2, 1.2], XLength=1.6, YLength=0.3, ZLength=1.4)
bdisp = Show(box, view)
bdisp.ColorArrayName = ["POINTS", ""]
bdisp.DiffuseColor = [0.2, 0.8, 0.3]
bdisp.Opacity = 0.5
disp.Opacity = 0.4


def shot(name):
    return psl_pv_scene.screenshot(view, outdir, name)


def timed(name, repeats=5):
    """Median seconds of a still render of the view (after one warm-up)."""
    Render(view)
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        view.StillRender()
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


images, plans, costs = {}, {}, {}
for peeling in (1, 0):
    view.DepthPeeling = peeling
    tag = "peel" if peeling else "nopeel"
    disp.Representation = "Surface"
    images["surface_" + tag] = shot("surface_" + tag)
    costs["surface_" + tag] = timed(tag)
    disp.Representation = "Parallel Surface LIC"
    disp.LICIntensity = 0.0
    images["plain_" + tag] = shot("plain_" + tag)
    disp.LICIntensity = 0.8
    images["lic_" + tag] = shot("lic_" + tag)
    plans[tag] = psl_pv_scene.render_report(view, disp)[0]
    costs["translucent_" + tag] = timed(tag)
view.DepthPeeling = 1
# the sphere's part behind the translucent teapot: hidden, the teapot's pixels there change
sphere_disp = [r for r in view.Representations if r is not disp and r is not bdisp and
               r.GetXMLName() != "GridAxesRepresentation"]
for r in sphere_disp:
    r.Visibility = 0
images["lic_nosphere"] = shot("lic_nosphere")
disp.Representation = "Surface"
images["surface_nosphere"] = shot("surface_nosphere")
disp.Representation = "Parallel Surface LIC"
for r in sphere_disp:
    r.Visibility = 1
# Opacity 1: an opaque LIC surface behind the translucent box (the frame without skins)
disp.Opacity = 1.0
images["lic_opaque"] = shot("lic_opaque")
costs["opaque_peel"] = timed("opaque")
view.DepthPeeling = 0
costs["opaque_nopeel"] = timed("opaque")
view.DepthPeeling = 1
disp.LICIntensity = 0.0
images["plain_opaque"] = shot("plain_opaque")
disp.Representation = "Surface"
images["surface_opaque"] = shot("surface_opaque")

if root:
    results = []
    numbers = {"ranks": ranks, "seconds": costs}
    for tag in ("peel", "nopeel"):
        s, p = pic.read_png(images["surface_" + tag]), pic.read_png(images["plain_" + tag])
        lic = pic.read_png(images["lic_" + tag])
        w2 = pic.within(s, p, 2)
        results.append(("%s: LICIntensity 0 against Surface at Opacity 0.4 (>= 99%% within 2/255)"
                        % tag, w2 >= 0.99, "%.4f within 2/255, max %d" % (
                            w2, int(np.abs(s - p).max()))))
        teapot_px = np.abs(lic - p).max(axis=2) > 0
        c_lic = pic.neighbour_contrast(lic, mask=teapot_px)
        c_plain = pic.neighbour_contrast(p, mask=teapot_px)
        results.append(("%s: streaks through the layers (contrast > 2x LICIntensity 0's)" % tag,
                        teapot_px.sum() > 5000 and c_lic > 2 * c_plain,
                        "%d px with LIC; neighbour contrast %.2f against %.2f" % (
                            teapot_px.sum(), c_lic, c_plain)))
        results.append(("%s: the stage plan names the translucent frame" % tag,
                        "translucent" in plans[tag] and "skins" in plans[tag],
                        [ln.strip() for ln in plans[tag].splitlines() if "skins" in ln][:1]))
        numbers[tag] = {"within2_vs_surface": w2, "contrast_lic": c_lic,
                        "contrast_plain": c_plain}
    s, p = pic.read_png(images["surface_opaque"]), pic.read_png(images["plain_opaque"])
    w2 = pic.within(s, p, 2)
    results.append(("Opacity 1 behind a translucent box: LICIntensity 0 against Surface "
                    "(>= 99% within 2/255)", w2 >= 0.99, "%.4f within 2/255, max %d" % (
                        w2, int(np.abs(s - p).max()))))
    numbers["opaque_within2_vs_surface"] = w2
    a, b = pic.read_png(images["lic_peel"]), pic.read_png(images["lic_nosphere"])
    seen = (np.abs(a - b).max(axis=2) > 8).sum()
    results.append(("the opaque sphere is seen through the translucent LIC teapot", seen > 500,
                    "%d px change when the sphere is hidden" % seen))
    for k in ("peel", "nopeel"):
        numbers["cost_ratio_" + k] = costs["translucent_" + k] / max(costs["opaque_" + k], 1e-9)
    print("seconds per still render (median of 5): " + ", ".join(
        "%s %.4f" % kv for kv in sorted(costs.items())))
    if reference:
        # ParaView composites translucent geometry of several ranks by depth (IceT), so its own
        # Surface representation differs between 1 and N ranks where translucent layers of
        # different ranks overlap; ours must differ no more than it does in the same state
        def against_reference(name):
            return pic.compare(pic.read_png(images[name]),
                               pic.read_png(os.path.join(reference, name + ".png")))
        pairs = [("lic_peel", "surface_peel"), ("plain_peel", "surface_peel"),
                 ("lic_nopeel", "surface_nopeel"), ("plain_nopeel", "surface_nopeel"),
                 ("lic_nosphere", "surface_nosphere"), ("lic_opaque", "surface_opaque"),
                 ("plain_opaque", "surface_opaque")]
        for ours, theirs in pairs:
            a, b = against_reference(ours), against_reference(theirs)
            ok = a.get("ok_shape") and b.get("ok_shape") and a["covered"] > 0 and \
                a["within1"] >= b["within1"] - 0.002
            results.append(("%s: %d ranks against 1, no worse than %s's" % (ours, ranks, theirs),
                            ok, "%.6f within 1/255 (max %s) against %.6f (max %s)" % (
                                a.get("within1", 0), a.get("max"), b.get("within1", 0),
                                b.get("max"))))
            numbers.setdefault("ranks_vs_1", {})[ours] = a
            numbers["ranks_vs_1"][theirs] = b
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        panels = [("surface_peel", "Surface, Opacity 0.4"), ("plain_peel", "ours, LICIntensity 0"),
                  ("lic_peel", "ours, LIC (depth peeling)"), ("lic_nopeel", "ours, LIC (OIT)")]
        fig, axes = plt.subplots(1, len(panels), figsize=(3.4 * len(panels), 2.9))
        for ax, (name, title) in zip(axes, panels):
            crop = pic.read_png(images[name])[::-1][90:310, 70:370]
            ax.imshow(crop.astype(np.uint8), origin="upper")
            ax.set_title(title, fontsize=9)
            ax.axis("off")
        fig.tight_layout()
        fig.savefig(os.path.join(outdir, "translucent.png"), dpi=80)
    except ImportError:
        print("(matplotlib missing: no figure)")
    with open(os.path.join(outdir, "translucent.json"), "w") as f:
        json.dump(numbers, f, indent=1, default=float)
    pic.report_results(results, os.path.join(outdir, "translucent.ok"), "translucent")
