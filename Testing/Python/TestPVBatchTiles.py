"""pvbatch test: screenshots larger than the view (rendered by ParaView in tiles) equal a render of
a view of that size.

    [mpirun -np N] pvbatch [--symmetric] TestPVBatchTiles.py PLUGIN OUTDIR [REFERENCE_DIR]

The tests' teapot with its sphere in a 300x300 view, coloured by |V|, FXAA off (ParaView's FXAA
runs per tile, so with FXAA no representation's tiles equal a direct render). SaveScreenshot at
2x and 4x the view (ImageResolution 600x600 and 1200x1200: 4 and 16 tiles) and at 700x500
(ParaView resizes the view to 175x125 and renders 4x4 tiles) against the view resized to that
size and saved at its own size (and a 2x screenshot again after NumberOfSteps changed: its tiles
must not reuse the earlier screenshot's LIC): >= 99.9% of the covered pixels within 1/255, no 8-row band
above 0.25/255, and the stage plan names the tile; on one rank the tiles after the first shade
the whole image's LIC computed for the first (the plan says so). The same for the built-in Surface LIC is
measured and reported on one rank (not asserted: its streaks break at the tile borders). With REFERENCE_DIR
(a separate 1-rank run) the tiled images are compared with its direct renders (none is rendered
again) and with its tiled images. Writes
OUTDIR/tiles.ok only if every check passes.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403

import psl_image_compare as pic
import psl_pv_scene

plugin, outdir = sys.argv[1], sys.argv[2]
reference = sys.argv[3] if len(sys.argv) > 3 else None
root, ranks = psl_pv_scene.start(plugin, outdir)
GetSettingsProxy("RenderViewSettings").UseFXAA = 0
psl_pv_scene.SIZE = [300, 300]
view = CreateView("RenderView")
sl, disp = psl_pv_scene.build_scene(view)
ColorBy(disp, ("POINTS", "V", "Magnitude"))
lut = GetColorTransferFunction("V")
lut.AutomaticRescaleRangeMode = "Never"
lut.RescaleTransferFunction(0.0, 3.0)


# (ImageResolution, name): 2x and 4x the view, and 700x500, for which ParaView resizes the view to
# 175x125 and renders 4x4 tiles
SHOTS = [([600, 600], "2x"), ([1200, 1200], "4x"), ([700, 500], "700x500")]


def images(rep, tag):
    """(tiled, direct, plan, seconds tiled, seconds direct) per shot for representation `rep`."""
    import time
    disp.Representation = rep
    out = {}
    for size, k in SHOTS:
        view.ViewSize = [300, 300]
        Render(view)
        tiled = os.path.join(outdir, "%s_tiled_%s.png" % (tag, k))
        t0 = time.time()
        SaveScreenshot(tiled, view, ImageResolution=size)
        t1 = time.time()
        plan = ""
        if rep == "Parallel Surface LIC":
            disp.UpdatePropertyInformation()
            plan = disp.GetPropertyValue("LastStagePlan")
        direct = os.path.join(outdir, "%s_direct_%s.png" % (tag, k))
        t2 = time.time()
        if reference:
            # several ranks: against the 1-rank run's direct render (fewer resized renders, in
            # which ParaView's delivery hang of issue 29 showed twice in this test)
            direct = os.path.join(reference, os.path.basename(direct))
        else:
            view.ViewSize = size
            Render(view)
            t2 = time.time()
            SaveScreenshot(direct, view, ImageResolution=size)
        out[k] = (tiled, direct, plan, t1 - t0, time.time() - t2)
    view.ViewSize = [300, 300]
    return out


ours = images("Parallel Surface LIC", "ours")
builtin = {}
if ranks == 1:
    # (one rank: the reuse of the whole image's LIC, and the built-in; several ranks compute every
    # tile's whole image, the longest part of the test)
    # a setting changed between two screenshots: the later one's tiles must not reuse the earlier
    disp.NumberOfSteps = 12
    SHOTS = [([600, 600], "2x_12steps")]
    ours.update(images("Parallel Surface LIC", "ours"))
    disp.NumberOfSteps = 40
    SHOTS = [([600, 600], "2x"), ([1200, 1200], "4x"), ([700, 500], "700x500")]
    builtin = images("Surface LIC", "builtin")

if root:
    results = []
    for k, (tiled, direct, plan, ttiled, tdirect) in ours.items():
        st = pic.compare(pic.read_png(tiled), pic.read_png(direct))
        ok = st.get("ok_shape") and st["covered"] > 0 and st["within1"] >= 0.999 and \
            st["band"] <= 0.25
        results.append(("ours: %s tiled screenshot = a view of that size" % k, ok,
                        "%.6f within 1/255, max %s, band %.3f (%d px); %.2f s tiled, %.2f s "
                        "direct" % (st.get("within1", 0), st.get("max"), st.get("band", 0),
                                    st.get("covered", 0), ttiled, tdirect)))
        tile_line = [line.strip() for line in plan.splitlines() if line.strip().startswith("tiles")]
        results.append(("ours: %s: the stage plan names the tile" % k,
                        bool(tile_line) and "whole" in tile_line[0],
                        tile_line[0] if tile_line else "(no tiles line)"))
        if ranks == 1:
            # one rank: the last tile shades the whole image's LIC computed for the first
            reused = "computed for an earlier tile" in plan
            results.append(("ours: %s: the last tile reuses the whole image's LIC" % k, reused,
                            [line.strip() for line in plan.splitlines()
                             if line.strip().startswith("lic")][:1]))
        if k not in builtin:
            continue
        bt, bd, _, bttiled, btdirect = builtin[k]
        sb = pic.compare(pic.read_png(bt), pic.read_png(bd))
        results.append(("built-in (reported): %s tiled against the view of that size" % k, True,
                        "%.4f within 1/255, max %s; %.2f s tiled, %.2f s direct" % (
                            sb.get("within1", 0), sb.get("max"), bttiled, btdirect)))
        if reference:
            for name in (tiled,):
                st = pic.compare(pic.read_png(name),
                                 pic.read_png(os.path.join(reference, os.path.basename(name))))
                results.append(("%s: %d ranks against the 1-rank run" % (
                    os.path.basename(name), ranks), pic.pieces_bounds_ok(st),
                    "%.6f within 1/255, max %s, band %.3f" % (
                        st.get("within1", 0), st.get("max"), st.get("band", 0))))
    pic.report_results(results, os.path.join(outdir, "tiles.ok"), " (%d rank(s))" % ranks)
