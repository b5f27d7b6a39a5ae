"""pvbatch test: a view with the view's FXAA on (ParaView's default) shows everything that is not
a LIC surface anti-aliased as without our representation, on any number of ranks.

    [mpirun -np N] pvbatch [--symmetric] TestPVBatchFXAA.py PLUGIN OUTDIR SCENE [REFERENCE_DIR]

SCENE "slice": the tests' slice of a distributed Wavelet coloured by RTData, its outline (lines)
and an opaque sphere (Surface representation) that cuts into the slice; "teapot": the tests'
teapot with its sphere and the teapot's outline. UseFXAA on. The LIC surface is rendered as
"Surface" and as "Parallel Surface LIC":
- ours with LICIntensity 0 against the Surface representation: >= 99% of covered pixels within
  2/255 (FXAA on both: silhouettes, the lines and the sphere's edges anti-aliased alike);
- the lines' pixels (those that change when the outline is hidden) with ours shown: their count
  within 2% of the count with the Surface representation, and within 2/255 there on >= 99%;
- with the LIC on, FXAA on and off: both images are written (the docs measure what FXAA does to
  the streaks), and the stage plan says where FXAA ran;
- with REFERENCE_DIR (a separate 1-rank run), the N-rank images against it. FXAA runs after the
  stripes are assembled, on the same pixels on any rank count: the teapot (the same surface on
  any number of ranks; the stripes assemble the 1-rank image bit for bit) 100% within 1/255 with
  and without LIC and FXAA (measured: identical); the slice, which ParaView cuts differently on 1
  and N ranks (its Surface representation differs by 1/255 on about 2% of the pixels), within the
  pieces bounds, and the LIC with FXAA there 99.9% within 1/255 and no 8-row band above 0.25/255
  (FXAA turns its inputs' 1/255 differences into up to 6/255 on a few pixels).
An Opacity below 1 makes a translucent frame (TestPVBatchTranslucent.py checks its images): the
stage plan says so, with no warning.
Writes OUTDIR/fxaa.ok only if every check passes.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403

import psl_image_compare as pic
import psl_pv_scene

plugin, outdir, scene = sys.argv[1], sys.argv[2], sys.argv[3]
reference = sys.argv[4] if len(sys.argv) > 4 else None
root, ranks = psl_pv_scene.start(plugin, outdir)

view = CreateView("RenderView")
view.UseFXAA = 1
if scene == "slice":
    sl, disp = psl_pv_scene.build_slice_scene(view)
    ColorBy(disp, ("POINTS", "RTData"))
    lut = GetColorTransferFunction("RTData")
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(60.0, 280.0)
    sphere = Sphere(Center=[12, -8, 8], Radius=14, ThetaResolution=48, PhiResolution=48)
    sdisp = Show(sphere, view)
    sdisp.ColorArrayName = ["POINTS", ""]
    sdisp.DiffuseColor = [0.9, 0.45, 0.2]
    # an oblique camera: the slice's and the outline's edges are slanted lines (FXAA's case)
    psl_pv_scene.setup_view(view, [60, -90, 110], [0, 0, 0], [0, 0, 1])
else:
    sl, disp = psl_pv_scene.build_scene(view)
outline = Outline(Input=sl)
odisp = Show(outline, view)
odisp.ColorArrayName = ["POINTS", ""]
odisp.DiffuseColor = [1.0, 1.0, 1.0]
odisp.AmbientColor = [1.0, 1.0, 1.0]


def shot(name):
    return psl_pv_scene.screenshot(view, outdir, name)


def plan_line(stage):
    disp.UpdatePropertyInformation()
    for line in disp.GetPropertyValue("LastStagePlan").splitlines():
        if line.strip().startswith(stage):
            return line.strip()
    return ""


disp.Representation = "Surface"
surface = shot("surface")
Hide(outline, view)
surface_nolines = shot("surface_nolines")
Show(outline, view)
disp.Representation = "Parallel Surface LIC"
disp.LICIntensity = 0.0
plain = shot("plain")
Hide(outline, view)
plain_nolines = shot("plain_nolines")
Show(outline, view)
disp.LICIntensity = 0.8
lic = shot("lic")
fxaa_plan = plan_line("fxaa")
view.UseFXAA = 0
lic_nofxaa = shot("lic_nofxaa")
view.UseFXAA = 1
# Opacity below 1: a translucent frame, named by the stage plan
disp.Opacity = 0.4
opacity_plan, opacity_warning = psl_pv_scene.render_report(view, disp)
disp.Opacity = 1.0

if root:
    results = []
    a, b = pic.read_png(surface), pic.read_png(plain)
    w2 = pic.within(a, b, 2)
    d = np.abs(a - b).max(axis=2)
    results.append(("LICIntensity 0 against Surface, FXAA on (>= 99% within 2/255)", w2 >= 0.99,
                    "%.4f within 2/255, max %d" % (w2, int(d.max()))))

    def line_pixels(with_lines, without):
        x, y = pic.read_png(with_lines), pic.read_png(without)
        return np.abs(x - y).max(axis=2) > 2

    ls, lo = line_pixels(surface, surface_nolines), line_pixels(plain, plain_nolines)
    ratio = lo.sum() / max(1, ls.sum())
    lw = pic.within(a, b, 2, mask=ls | lo)
    results.append(("lines' pixels with ours shown within 2% of the Surface view's",
                    abs(ratio - 1) <= 0.02 and ls.sum() > 200,
                    "%d against %d px (%.4f); %.4f of them within 2/255" % (
                        lo.sum(), ls.sum(), ratio, lw)))
    results.append(("the lines' pixels equal (>= 99% within 2/255)", lw >= 0.99, "%.4f" % lw))
    c_on = pic.neighbour_contrast(pic.read_png(lic))
    c_off = pic.neighbour_contrast(pic.read_png(lic_nofxaa))
    results.append(("streaks with FXAA on and off", c_on > 4 and c_off > 4,
                    "neighbour contrast %.2f (FXAA on) / %.2f (off), ratio %.3f" % (
                        c_on, c_off, c_on / max(c_off, 1e-9))))
    results.append(("Opacity 0.4: a translucent frame (stage plan), no warning",
                    "translucent" in opacity_plan and "skins" in opacity_plan and
                    "Opacity" not in opacity_warning, opacity_warning.strip()[:90]))
    if ranks == 1:
        results.append(("one rank: the pass ran FXAA (stage plan)", "ran" in fxaa_plan,
                        fxaa_plan))
    else:
        results.append(("several ranks: FXAA after compositing (the pass skipped it)",
                         "skipped" in fxaa_plan, fxaa_plan))
    if reference:
        for name in ("plain", "lic", "lic_nofxaa", "surface"):
            st = pic.compare(pic.read_png(os.path.join(outdir, name + ".png")),
                             pic.read_png(os.path.join(reference, name + ".png")))
            strict = scene == "teapot"
            if strict:
                # the same surface on any rank count: the stripes assemble the 1-rank image bit
                # for bit, so FXAA (after the assembly) gives it too
                ok = pic.stripes_bounds_ok(st) and st["within1"] >= 1.0
                kind = "stripes, 100%"
            elif name == "lic":
                # FXAA on the streaks: 99.9% within 1/255 and no band above 0.25/255; the few
                # pixels FXAA amplifies a 1/255 difference at are reported (max), not bounded
                ok = st.get("ok_shape") and st["covered"] > 0 and st["within1"] >= 0.999 and \
                    st["band"] <= 0.25
                kind = "99.9%, band"
            else:
                ok = pic.pieces_bounds_ok(st)
                kind = "pieces"
            results.append(("%s: %d ranks against the 1-rank run (%s bounds)" % (
                name, ranks, kind), ok,
                            "%.6f within 1/255, max %s, band %.3f" % (
                                st.get("within1", 0), st.get("max"), st.get("band", 0))))
    pic.report_results(results, os.path.join(outdir, "fxaa.ok"), " (%s, %d rank(s))" % (scene, ranks))
