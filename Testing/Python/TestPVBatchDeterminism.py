"""pvbatch test: the same image on every run and at every rank count, for every setting case.

    [mpirun -np N] pvbatch [--symmetric] TestPVBatchDeterminism.py PLUGIN OUTDIR [REFERENCE ...]

Scenes: the tests' teapot (its patches split among the ranks), a sphere that ParaView's Sphere
source splits into pieces on several ranks (the pieces share edges) and the tests' Wavelet slice
(its pieces meet along ParaView's data partitions), each with Distributed and Replicated
delivery. Cases: the defaults (the enhanced LIC), every contrast mode (LIC Only, Color Only, LIC
and Color, with and without RobustContrast), AntiAlias 3 and 8, the single-pass LIC, Multiply and
Lightness. Each case is rendered and saved as OUTDIR/<scene>_<delivery>_<case>.png.

With REFERENCE directories (the other runs' OUTDIRs: a separate 1-rank run and a second N-rank
run), every image against each reference: 100% of the covered pixels within 1/255 (the count of
pixels that differ at all is reported; measured: none), the slice included (its triangles, cut
from ParaView's pieces, have no point normals: the LIC's projection takes each triangle's own, so
the seams between the pieces do not show). Writes
OUTDIR/determinism.json (the statistics of every comparison) and OUTDIR/determinism.ok only if
every comparison passes.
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
references = sys.argv[3:]
root, ranks = psl_pv_scene.start(plugin, outdir)

CASES = [
    ("default", {}),
    ("contrast_lic", {"PSLEnhanceContrast": "LIC Only"}),
    ("contrast_color", {"PSLEnhanceContrast": "Color Only"}),
    ("contrast_both", {"PSLEnhanceContrast": "LIC and Color"}),
    ("contrast_both_robust", {"PSLEnhanceContrast": "LIC and Color", "RobustContrast": 1}),
    ("antialias3", {"PSLAntiAlias": 3, "PSLEnhanceContrast": "LIC Only"}),
    ("antialias8", {"PSLAntiAlias": 8}),
    ("single_pass", {"PSLEnhancedLIC": 0}),
    ("multiply", {"PSLColorMode": "Multiply", "PSLEnhanceContrast": "Color Only"}),
    ("lightness", {"PSLColorMode": "Lightness"}),
]


def sphere_scene(view):
    """A sphere split by ParaView into pieces (one per rank), with a swirling point field."""
    sphere = Sphere(Radius=1.0, ThetaResolution=96, PhiResolution=96)
    calc = Calculator(Input=sphere, ResultArrayName="V", AttributeType="Point Data")
    calc.Function = "-coordsY*iHat + coordsX*jHat + 0.5*coordsZ*(coordsX*iHat + coordsY*jHat)"
    disp = Show(calc, view)
    disp.Representation = "Parallel Surface LIC"
    disp.ColorArrayName = ["POINTS", ""]
    disp.SelectInputVectors = ["POINTS", "V"]
    psl_pv_scene.setup_view(view, [0, -3.6, 1.8], [0, 0, 0], [0, 0, 1])
    return calc, disp


names = []
with open(os.path.join(outdir, "ranks.txt"), "w") as f:
    f.write("%d\n" % ranks)
for scene in ("teapot", "sphere", "slice"):
    view = CreateView("RenderView")
    view.UseFXAA = 0
    if scene == "slice":
        source, disp = psl_pv_scene.build_slice_scene(view)
    elif scene == "teapot":
        source, disp = psl_pv_scene.build_scene(view, with_sphere=False)
    else:
        source, disp = sphere_scene(view)
    for delivery in ("Distributed", "Replicated"):
        disp.SurfaceDelivery = delivery
        for case, settings in CASES:
            defaults = {}
            for prop, value in settings.items():
                defaults[prop] = disp.GetPropertyValue(prop)
                disp.SetPropertyWithName(prop, value)
            name = "%s_%s_%s" % (scene, delivery.lower(), case)
            psl_pv_scene.screenshot(view, outdir, name)
            names.append(name)
            for prop, value in defaults.items():
                disp.SetPropertyWithName(prop, value)
    Delete(view)
    del view

if root:
    results, numbers = [], {"ranks": ranks}
    for ref in references:
        with open(os.path.join(ref, "ranks.txt")) as f:
            ref_ranks = int(f.read())
        for name in names:
            a = pic.read_png(os.path.join(outdir, name + ".png"))
            b = pic.read_png(os.path.join(ref, name + ".png"))
            st = pic.compare(a, b)
            if st.get("ok_shape"):
                cov = (a.max(axis=2) > 0) | (b.max(axis=2) > 0)
                st["differing"] = int((np.abs(a - b).max(axis=2)[cov] > 0).sum())
            ok = st.get("ok_shape") and st["covered"] > 0 and st["within1"] >= 1.0
            results.append(("%s against %s (%d rank(s))" % (
                name, os.path.basename(ref.rstrip("/")), ref_ranks), ok,
                "%.6f within 1/255, %s px differ, max %s" % (
                    st.get("within1", 0), st.get("differing"), st.get("max"))))
            numbers.setdefault(ref, {})[name] = st
    with open(os.path.join(outdir, "determinism.json"), "w") as f:
        json.dump(numbers, f, indent=1, default=float)
    pic.report_results(results, os.path.join(outdir, "determinism.ok"), "determinism")
