"""Ours against ParaView 5.11's built-in "Surface LIC" inside ParaView (pvbatch), one rank count
per run:

    LP_NUM_THREADS=1 mpirun -np N pvbatch --symmetric pv_compare_builtin.py PLUGIN OUTDIR
        --only ours|builtin [--frames 10] [--warmup 2] [--size 800] [--rounds 2]

The shared test scene (psl_pv_scene.py: the teapot, its patches split among the ranks, a swirl
as point vectors), the same camera path (10 degrees of azimuth a frame), 40 steps each way, no
enhanced LIC, no contrast enhancement, normalised vectors, and streaks of the same length (the
built-in turns a step size s into s*sqrt(2) pixels on a square view, so it gets 0.25/sqrt(2)).
One representation per process (--only), run in rounds (warm-up frames untimed); each frame's
wall time is
Render() on the root (every rank takes part: the frame ends with IceT's compositing). Writes
OUTDIR/np<N>_<ours|builtin>.json and the start view of each as OUTDIR/np<N>_<ours|builtin>.png; on more than one
rank also the same with the whole surface moved to one rank (..._onerank.png), each
representation's 1-rank image under the same (IceT) rendering.
"""
import argparse
import json
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

import psl_pv_scene

ap = argparse.ArgumentParser()
ap.add_argument("plugin")
ap.add_argument("out")
ap.add_argument("--frames", type=int, default=36)
ap.add_argument("--warmup", type=int, default=2)
ap.add_argument("--size", type=int, default=800)
ap.add_argument("--rounds", type=int, default=1)
ap.add_argument("--delivery", default="Distributed", choices=["Distributed", "Replicated"],
                help="ours: how the surface reaches the ranks")
ap.add_argument("--only", choices=["ours", "builtin"], required=True,
                help="one representation per process: after the built-in's frames, ours ran "
                     "2.5x slower in the same pvbatch (its GL state or memory; not investigated)")
args = ap.parse_args()
pm = servermanager.vtkProcessModule.GetProcessModule()
ranks = pm.GetNumberOfLocalPartitions()
root = pm.GetPartitionId() == 0
LoadPlugin(args.plugin, remote=False)
psl_pv_scene.SIZE = [args.size, args.size]

results = {"ranks": ranks, "size": args.size, "frames": args.frames, "steps": 40, "times": {}}
views = {}
rep_name = {"ours": "Parallel Surface LIC", "builtin": "Surface LIC"}[args.only]
label = args.only + ("_replicated" if args.only == "ours" and args.delivery == "Replicated" else "")
configs = [(label, rep_name, False)]
if ranks > 1:
    # the same representation with the whole surface on one rank (the 1-rank image under the
    # same parallel rendering)
    configs.append((label + "_onerank", rep_name, True))
for name, rep, one in configs:
    view = CreateView("RenderView")
    src, disp = psl_pv_scene.build_scene(view, rep, steps=40, on_one_rank=one, with_sphere=False)
    # (RK4 and PixelCountFactor 5: the settings of the recorded table; the defaults are now RK2
    # and 8)
    psl_pv_scene.equal_settings(disp, name.startswith("ours"), "RK4")
    if name.startswith("ours"):
        disp.PixelCountFactor = 5
        if not one:
            disp.SurfaceDelivery = args.delivery
    views[name] = view
    results["times"][name] = []

for rnd in range(args.rounds):
    for name, view in views.items():
        # the same camera path in every round (on the camera itself: the view's camera
        # properties do not see the Azimuth() calls, so setting them again changes nothing)
        cam = view.GetActiveCamera()
        cam.SetPosition(5.5, -7.5, 4.5)
        cam.SetFocalPoint(0, 0, 1.4)
        cam.SetViewUp(0, 0, 1)
        for f in range(args.warmup):
            Render(view)
        for f in range(args.frames):
            cam.Azimuth(10)
            t0 = time.time()
            Render(view)
            results["times"][name].append(time.time() - t0)
        cam.SetPosition(5.5, -7.5, 4.5)  # the image compared: the start view
        cam.SetFocalPoint(0, 0, 1.4)
        cam.SetViewUp(0, 0, 1)
        Render(view)
        if rnd == args.rounds - 1:
            SaveScreenshot(os.path.join(args.out, "np%d_%s.png" % (ranks, name)), view,
                           ImageResolution=psl_pv_scene.SIZE)
if root:
    results["delivery"] = args.delivery
    with open(os.path.join(args.out, "np%d_%s.json" % (ranks, label)), "w") as f:
        json.dump(results, f, indent=1)
    for name, t in results["times"].items():
        s = sorted(t)
        print("%d rank(s) %s: median frame %.1f ms" % (ranks, name, 1e3 * s[len(s) // 2]))
