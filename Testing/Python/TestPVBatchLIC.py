"""pvbatch test of the "Parallel Surface LIC" representation on ParaView's distributed data.

    [mpirun -np N] pvbatch TestPVBatchLIC.py PLUGIN OUT.png [--reference REF.png] [--baseline B.png]
                   [--delivery Distributed|Replicated] [--representation NAME]

Renders the shared test scene (psl_pv_scene.py: a slice of a distributed Wavelet, whose pieces
meet along the data partitions across the view), saves OUT.png and, on request, compares it with
the 1-rank image REF.png (the stripes issue's bounds) and with a stored baseline. Also checks the
stage plan (every rank ran the distributed exchange) and, on one rank, the Python property names
and defaults. Writes OUT.png.ok only if every check passes (see the end).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

import psl_image_compare as pic
import psl_pv_scene

ap = argparse.ArgumentParser()
ap.add_argument("plugin")
ap.add_argument("out")
ap.add_argument("--reference")
ap.add_argument("--self-reference", action="store_true",
                help="in the same session first render the one-rank LIC (Replicated delivery, "
                     "Stripe Compositing off: every rank renders the whole image alone) and "
                     "compare the parallel image with it")
ap.add_argument("--baseline")
ap.add_argument("--delivery", default="Distributed")
ap.add_argument("--representation", default="Parallel Surface LIC")
ap.add_argument("--scene", default="teapot", choices=["teapot", "slice"],
                help="teapot: the plugin's teapot and a sphere; slice: a tilted slice of a "
                     "distributed Wavelet with a Calculator vector field (full coverage)")
ap.add_argument("--volume", action="store_true",
                help="vectors from a 3D vector volume resampled onto the surface (the seed's scene)")
args = ap.parse_args()

LoadPlugin(args.plugin, remote=False)
pm = servermanager.vtkProcessModule.GetProcessModule()
ranks = pm.GetNumberOfLocalPartitions()
# with pvbatch --symmetric every rank runs this script: all render, the root alone checks
root = pm.GetPartitionId() == 0
view = CreateView("RenderView")
# the LIC's stripes bounds and baselines without FXAA (the view's FXAA has its own test,
# TestPVBatchFXAA.py: it anti-aliases the streaks too, spreading 1/255 differences)
view.UseFXAA = 0
if args.scene == "slice":
    sl, disp = psl_pv_scene.build_slice_scene(view, args.representation)
else:
    sl, disp = psl_pv_scene.build_scene(view, args.representation, from_volume=args.volume)
failures = []
if args.representation == "Parallel Surface LIC":
    disp.SurfaceDelivery = args.delivery
    if ranks == 1:
        # Python names and defaults (the shared ones are also the built-in Surface LIC's)
        expect = {"NumberOfSteps": 40, "StepSize": 0.25, "LICIntensity": 0.8, "LoadBalancing": "Pixel counting",
                  "BufferZoneScale": 1.0, "PixelCountFactor": 8, "MinimumStripeHeight": 8,
                  "TimeBalanceDamping": 0.75, "CompressStripes": 1, "LICIntegrator": "RK2",
                  "PSLEnhancedLIC": 1, "PSLEnhanceContrast": "Off", "LogFrames": 0,
                  "LowLICContrastEnhancementFactor": 0.0, "HighLICContrastEnhancementFactor": 0.0}
        probe_view = CreateView("RenderView")
        probe = Show(sl, probe_view)
        probe.Representation = "Parallel Surface LIC"
        for name, value in expect.items():
            got = probe.GetPropertyValue(name)
            if got != value and not (isinstance(value, float) and abs(got - value) < 1e-12):
                failures.append("property %s: %r, expected default %r" % (name, got, value))
        print("property defaults checked: %d" % len(expect))

def one_rank_reference(path):
    """The one-rank LIC of the current camera in this session: the whole surface on every rank
    (Replicated), no stripes (each rank renders the whole image alone)."""
    disp.SurfaceDelivery = "Replicated"
    disp.StripeCompositing = 0
    Render(view)
    SaveScreenshot(path, view, ImageResolution=psl_pv_scene.SIZE)
    disp.StripeCompositing = 1
    disp.SurfaceDelivery = args.delivery


selfref = None
moved = None
if args.self_reference and args.representation == "Parallel Surface LIC":
    selfref = args.out.replace(".png", "_onerank.png")
    one_rank_reference(selfref)
    # a camera drag: parallel frames while the camera turns (balancing adapts, stripes move),
    # then the image of the last position against its own one-rank reference: no stale stripes
    cam = view.GetActiveCamera()
    for k in range(4):
        cam.Azimuth(10)
        Render(view)
    moved = (args.out.replace(".png", "_moved.png"), args.out.replace(".png", "_moved_onerank.png"))
    SaveScreenshot(moved[0], view, ImageResolution=psl_pv_scene.SIZE)
    one_rank_reference(moved[1])
    cam.Azimuth(-40)
Render(view)
SaveScreenshot(args.out, view, ImageResolution=psl_pv_scene.SIZE)
if args.representation == "Parallel Surface LIC" and ranks == 1:
    # a name shared with the built-in Surface LIC reaches our pass (on the probe, after the
    # screenshot)
    probe.NumberOfSteps = 12
    Render(probe_view)
    probe.UpdatePropertyInformation()
    lic = [l for l in str(probe.GetPropertyValue("LastStagePlan")).split("\n")
           if l.startswith("lic:")]
    print("with NumberOfSteps = 12: %s" % lic)
    if not lic or "12 steps" not in lic[0]:
        failures.append("disp.NumberOfSteps did not reach the pass: %s" % lic)
if args.representation == "Parallel Surface LIC":
    disp.UpdatePropertyInformation()
    plan = disp.GetPropertyValue("LastStagePlan")
    print("stage plan (root):\n" + str(plan))
    if ranks > 1:
        want = "distributed surfaces" if args.delivery == "Distributed" else "bricking: skipped"
        if want not in str(plan):
            failures.append("the root's plan lacks '%s'" % want)
        if "sort-first: on" not in str(plan):
            failures.append("the root's plan lacks 'sort-first: on'")


def check():
    img = pic.read_png(args.out)
    if selfref:
        st = pic.compare(img, pic.read_png(selfref))
        ok = pic.pieces_bounds_ok(st)
        print("against the one-rank LIC of this session: %s %s" % (st, "PASS" if ok else "FAIL"))
        if not ok:
            failures.append("differs from the one-rank LIC beyond the stripes bounds")
    if moved:
        st = pic.compare(pic.read_png(moved[0]), pic.read_png(moved[1]))
        ok = pic.pieces_bounds_ok(st)
        print("after a camera drag, against its one-rank LIC: %s %s" % (st, "PASS" if ok else "FAIL"))
        if not ok:
            failures.append("after a camera drag the image differs from its one-rank LIC")
    if args.reference:
        # a separate 1-rank pvbatch run (another process, another session): the image must not
        # depend on the number of ranks (the stripes bounds: 99.99% within 1/255, none above 16,
        # no 8-row band above 0.25/255)
        st = pic.compare(img, pic.read_png(args.reference))
        ok = pic.stripes_bounds_ok(st)
        print("against the separate 1-rank run: %s %s" % (st, "PASS" if ok else "FAIL"))
        if not ok:
            failures.append("differs from the separate 1-rank run beyond the stripes bounds")
    if args.baseline:
        st = pic.compare(img, pic.read_png(args.baseline))
        ok = pic.baseline_ok(st)
        print("against the baseline %s: %s %s" % (args.baseline, st, "PASS" if ok else "FAIL"))
        if not ok:
            failures.append("differs from the baseline")
    if args.representation == "Parallel Surface LIC":
        # streaks, not a plainly shaded surface: LIC has a strong pixel-to-pixel contrast
        # (a shaded surface changes by about 1/255 between neighbours)
        contrast = pic.neighbour_contrast(img)
        print("mean neighbour contrast on the surface: %.1f/255" % contrast)
        if contrast < 4:
            failures.append("no LIC streaks on the surface (neighbour contrast %.1f/255)" % contrast)
    covered = int((img.max(axis=2) > 0).sum())
    print("covered pixels: %d of %d" % (covered, img.shape[0] * img.shape[1]))
    if covered < 0.1 * img.shape[0] * img.shape[1]:
        failures.append("the surface covers too little of the image")
    for f in failures:
        print("FAIL: " + f)
    # the verdict is a file (OUT.ok): a sys.exit() from a pvbatch script crashes ParaView 5.11's
    # teardown of the views, so the script ends normally and ctest checks the file
    if os.path.exists(args.out + ".ok"):
        os.remove(args.out + ".ok")
    if not failures:
        with open(args.out + ".ok", "w") as f:
            f.write("ok\n")
    print("RESULT: " + ("PASS" if not failures else "FAIL"))


if root:
    check()
