"""Ours against ParaView 5.11's built-in "Surface LIC" at equal settings, one pvbatch rank (issue
16, part 1): scripts/bench equal.

    LP_NUM_THREADS=1 pvbatch pv_equal_settings.py PLUGIN OUT --only ours|builtin
        --scene teapot|slice [--frames 8] [--warmup 2] [--integrator RK4] [--tag T]

Scenes: the tests' teapot (psl_pv_scene.build_scene without its sphere: TeapotPSL Resolution 12,
a swirl as point vectors; about 104k covered pixels) and the tests' Wavelet slice
(build_slice_scene, the "full-coverage slice" of issue 16: it fills the middle of the view,
about 287k covered pixels of 640k). Settings of both: 40 steps each way of 0.25 px (the built-in's
step 0.25/sqrt(2): it scales it by sqrt(2) on a square view), single pass (no enhanced LIC), no
contrast enhancement, normalised vectors; ours with the integrator given (the built-in has RK4
only). The camera turns by +-0.01 degrees each frame, so every frame is computed afresh by both.
Writes OUT/<tag>_<scene>_<label>.json (label: --label, default ours|builtin) (wall time of each Render(), the covered pixels
of the start view counted from ours' frame summary or the image, the image itself as .png).
"""
import argparse
import json
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from paraview.simple import *  # noqa: F401,F403

import psl_pv_scene

ap = argparse.ArgumentParser()
ap.add_argument("plugin")
ap.add_argument("out")
ap.add_argument("--only", choices=["ours", "builtin"], required=True)
ap.add_argument("--scene", choices=["teapot", "slice"], required=True)
ap.add_argument("--frames", type=int, default=8)
ap.add_argument("--warmup", type=int, default=2)
ap.add_argument("--integrator", default="RK4", choices=["Euler", "RK2", "RK4"])
ap.add_argument("--tag", default="run")
ap.add_argument("--label", help="the name of the run in OUT (default: --only)")
args = ap.parse_args()
LoadPlugin(args.plugin, remote=False)
psl_pv_scene.SIZE = [800, 800]
view = CreateView("RenderView")
rep = {"ours": "Parallel Surface LIC", "builtin": "Surface LIC"}[args.only]
if args.scene == "teapot":
    src, disp = psl_pv_scene.build_scene(view, rep, with_sphere=False)
else:
    src, disp = psl_pv_scene.build_slice_scene(view, rep)
psl_pv_scene.equal_settings(disp, args.only == "ours", args.integrator)
cam = view.GetActiveCamera()
times = []
for k in range(args.warmup + args.frames):
    cam.Azimuth(0.01 if k % 2 else -0.01)
    t0 = time.perf_counter()
    Render(view)
    t1 = time.perf_counter()
    if k >= args.warmup:
        times.append(t1 - t0)
name = "%s_%s_%s" % (args.tag, args.scene, args.label or args.only)
png = os.path.join(args.out, name + ".png")
SaveScreenshot(png, view, ImageResolution=[800, 800])
json.dump({"scene": args.scene, "representation": args.only, "integrator":
           args.integrator if args.only == "ours" else "RK4", "frames_s": times,
           "png": os.path.basename(png)}, open(os.path.join(args.out, name + ".json"), "w"))
times.sort()
print("%s %s: median %.1f ms" % (args.scene, args.label or args.only,
                                  1e3 * times[len(times) // 2]))
