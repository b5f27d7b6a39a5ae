"""pvbatch test: the progressive LIC of interactive renders against still renders.

    [mpirun -np N] pvbatch --symmetric TestPVBatchInteractive.py PLUGIN OUTDIR [--size S]
                           [--reps R] [--bound B]

The slice scene at S x S (default 800) with InteractiveLIC "Progressive" (budget 0.3) and the
view's LOD Threshold 0 (every interactive render is an LOD render, as for large data). R
repetitions (default 5), each a still render (StillRender()) then three interactive renders
(InteractiveRender(), as a mouse drag makes them), timed on the root with the view's render
call; the camera turns by 0.2 degrees before every render. Checks:
- the interactive frames' median time is at most B (default 0.35) of the still frames' median;
- the stage plan of an interactive frame says the progressive quality and why;
- the still frame after the interaction equals a fresh still frame of the same camera;
- InteractiveLIC "Plain surface" draws no LIC in interactive frames, "Off" the full LIC.
Prints the times and the interactive frame's image difference from the still frame, writes
OUTDIR/interactive.json, and OUTDIR/interactive.ok only if every check passes.
"""
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403

import psl_image_compare as pic
import psl_pv_scene


def option(name, default):
    return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else default


plugin, outdir = sys.argv[1], sys.argv[2]
size = int(option("--size", "800"))
reps = int(option("--reps", "5"))
bound = float(option("--bound", "0.35"))
root, ranks = psl_pv_scene.start(plugin, outdir)
GetSettingsProxy("RenderViewSettings").UseFXAA = 0
view = CreateView("RenderView")
sl, disp = psl_pv_scene.build_slice_scene(view)
view.ViewSize = [size, size]
disp.InteractiveLIC = "Progressive"
disp.InteractiveLICBudget = 0.3
view.LODThreshold = 0.0
Render(view)


def timed(call):
    # (a lambda: paraview's proxy attributes are looked up when the call is made)
    GetActiveCamera().Azimuth(0.2)
    t0 = time.perf_counter()
    call()
    return time.perf_counter() - t0


still, interactive = [], []
timed(lambda: view.StillRender())  # warm-up: the still frame the model starts from
for r in range(reps):
    still.append(timed(lambda: view.StillRender()))
    for k in range(3):
        interactive.append(timed(lambda: view.SMProxy.InteractiveRender()))
disp.UpdatePropertyInformation()
plan = disp.GetPropertyValue("LastStagePlan")
ratio = sorted(interactive)[len(interactive) // 2] / sorted(still)[len(still) // 2]

checks = []
checks.append(("interactive frames within %.2f of the still frame's time" % bound,
               ratio <= bound, "median %.1f ms against %.1f ms: %.3f" % (
                   1e3 * sorted(interactive)[len(interactive) // 2],
                   1e3 * sorted(still)[len(still) // 2], ratio)))
line = [l for l in plan.splitlines() if l.startswith("interactive: progressive LIC")]
checks.append(("the stage plan says the progressive quality and why", bool(line),
               line[0][:110] if line else plan[:110]))
# the interactive frame's image, the still frame after it, and a fresh still frame
lod = psl_pv_scene.interactive_shot(view)
after = pic.read_png(psl_pv_scene.screenshot(view, outdir, "still_after", [size, size]))
Hide(sl, view)
disp2 = Show(sl, view)
disp2.Representation = "Parallel Surface LIC"
disp2.ColorArrayName = ["POINTS", ""]
disp2.SelectInputVectors = ["POINTS", "V"]
fresh = pic.read_png(psl_pv_scene.screenshot(view, outdir, "still_fresh", [size, size]))
st = pic.compare(fresh, after)
checks.append(("the still frame after the interaction equals a fresh one",
               st.get("covered", 0) > 1000 and st["max"] <= 1,
               "max %s/255 over %s px" % (st.get("max"), st.get("covered"))))
diff = pic.compare(after, lod.astype(after.dtype)) if root else {}
# the other modes: Plain surface (no LIC) and Off (the full LIC) in interactive frames
disp2.InteractiveLIC = "Plain surface"
psl_pv_scene.interactive_shot(view)
disp2.UpdatePropertyInformation()
plain_plan = disp2.GetPropertyValue("LastStagePlan")
disp2.InteractiveLIC = "Off (full LIC)"
psl_pv_scene.interactive_shot(view)
disp2.UpdatePropertyInformation()
full_plan = disp2.GetPropertyValue("LastStagePlan")
checks.append(("Plain surface: no LIC; Off: the full LIC, in interactive frames",
               "drawn as plain surfaces" in plain_plan and "lic: ran" in full_plan and
               "enhanced lic: ran" in full_plan and "progressive" not in full_plan,
               "plain %s, full %s" % ("drawn as plain surfaces" in plain_plan,
                                      "enhanced lic: ran" in full_plan)))
if root:
    result = {"ranks": ranks, "size": size, "still_s": still, "interactive_s": interactive,
              "ratio": ratio, "interactive_vs_still": diff, "plan": line[:1]}
    with open(os.path.join(outdir, "interactive.json"), "w") as f:
        json.dump(result, f, indent=1)
    print("interactive frame against the still frame: mean %.2f/255, within 1/255 %.1f%%" % (
        diff.get("mean", 0), 100 * diff.get("within1", 0)))
    pic.report_results(checks, os.path.join(outdir, "interactive.ok"),
                       " (%d rank(s), %dx%d)" % (ranks, size, size))
