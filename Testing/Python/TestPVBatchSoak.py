"""pvbatch soak: a long ParaView session with our representation, as a week of batch jobs has it.

    mpirun -np N pvbatch --symmetric TestPVBatchSoak.py PLUGIN OUTDIR [--frames F] [--warmup W]
                                                        [--rss-bound B]

A view with the tests' Wavelet slice and a 3-step time series (a sphere whose vectors change).
Before each frame one action, in turn: a property of the slice's display changes (NumberOfSteps
20 <-> 40), the slice's representation moves along Surface -> ours -> the built-in Surface LIC ->
ours, the sphere is hidden or shown, the view is resized (400x400 <-> 420x380), the time steps.
The actions repeat with a period of 60 frames, so from frame 60 on every frame's state was seen
in the first 60 frames. Per frame: a still render, the root's image, every rank's resident memory
(VmRSS) and open file descriptors.

Checks (root), written to OUTDIR/soak.json (with the per-frame series) and OUTDIR/soak.ok:
- every frame from frame 60 on within 1/255 (100% of the covered pixels) of the first frame of
  the same state (the frames that show the built-in Surface LIC from frame 120 on, against
  their state's frame of the second period: the built-in's first renders differ from its later
  ones, 96% within 1/255, max 40/255, measured);
- each rank's resident memory (the median of the last 50 frames) within B (default 1%) of its
  value after the warm-up (the median of frames W to W + 50; W default 50);
- each rank's open file descriptors at the end equal to their count at frame W;
- the GL objects of the root's context (textures, buffers, framebuffers, counted with glIs*
  through the first 20000 names) at the end equal to their count at frame W;
- no frame error (the pass's LastStagePlan has no "failed" line).
Prints a table; OUTDIR/soak.png plots the memory (matplotlib, when present).
"""
import argparse
import ctypes
import json
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

import psl_image_compare as pic
import psl_pv_scene

ap = argparse.ArgumentParser()
ap.add_argument("plugin")
ap.add_argument("outdir")
ap.add_argument("--frames", type=int, default=500)
ap.add_argument("--warmup", type=int, default=50)
ap.add_argument("--rss-bound", type=float, default=0.01,
                help="the largest resident memory growth after the warm-up (a fraction)")
args = ap.parse_args()
root, ranks = psl_pv_scene.start(args.plugin, args.outdir)
pm = servermanager.vtkProcessModule.GetProcessModule()
rank = pm.GetPartitionId()
comm = pm.GetGlobalController()
PERIOD = 60


def resident_bytes():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    return 0


def open_fds():
    return len(os.listdir("/proc/self/fd"))


def gl_objects(view):
    """Live textures, buffers and framebuffers of the view's context (glIs* over 20000 names)."""
    win = view.GetRenderWindow()
    win.MakeCurrent()
    gl = ctypes.CDLL("libGL.so.1")
    get = gl.glXGetProcAddressARB
    get.restype = ctypes.c_void_p
    proto = ctypes.CFUNCTYPE(ctypes.c_ubyte, ctypes.c_uint)
    counts = {}
    for name in ("glIsTexture", "glIsBuffer", "glIsFramebuffer"):
        fn = proto(get(name.encode()))
        counts[name[4:].lower()] = sum(1 for k in range(1, 20000) if fn(k))
    return counts


def grab(view):
    """The root's composited image of the last render (rows from the bottom)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    g = vtkWindowToImageFilter()
    g.SetInput(view.GetRenderWindow())
    g.ShouldRerenderOff()
    g.ReadFrontBufferOff()
    g.Update()
    img = g.GetOutput()
    w, h, _ = img.GetDimensions()
    return vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].astype(
        np.int32)


# ---- the scene: the slice (ours) and a 3-step time series (ours) ----
view = CreateView("RenderView")
view.UseFXAA = 0
view.ViewSize = [400, 400]
sl, disp = psl_pv_scene.build_slice_scene(view)
disp.ColorArrayName = ["POINTS", "RTData"]
series, sdisp, scene, times = psl_pv_scene.show_sphere_series(
    view, args.outdir, 18, center=(20.0, 10.0, 25.0), resolution=64)
REPS = ["Surface", "Parallel Surface LIC", "Surface LIC", "Parallel Surface LIC"]
SIZES = [[400, 400], [420, 380]]
state = {"steps": 0, "rep": 1, "sphere": 1, "size": 0, "time": 0}


def act(frame):
    """The frame's action (one of five, in turn)."""
    k = frame % 5
    if k == 0:
        state["steps"] ^= 1
        disp.NumberOfSteps = [40, 20][state["steps"]]
    elif k == 1:
        state["rep"] = (state["rep"] + 1) % 4
        disp.Representation = REPS[state["rep"]]
    elif k == 2:
        state["sphere"] ^= 1
        (Show if state["sphere"] else Hide)(series, view)
    elif k == 3:
        state["size"] ^= 1
        view.ViewSize = SIZES[state["size"]]
    else:
        state["time"] = (state["time"] + 1) % 3
        scene.AnimationTime = times[state["time"]]


first, series_out, failures = {}, [], []
worst = {"within1": 1.0, "frame": -1, "max": 0}
t0 = time.perf_counter()
gl_at_warmup = None
for frame in range(args.frames):
    act(frame)
    Render(view)
    rss, fds = resident_bytes(), open_fds()
    row = {"frame": frame, "rss": rss, "fds": fds}
    if disp.Representation == "Parallel Surface LIC":
        disp.UpdatePropertyInformation()
        plan = disp.GetPropertyValue("LastStagePlan")
        if "failed" in plan.lower():
            failures.append("frame %d: a stage failed: %s" % (frame, plan[:200]))
    if root:
        img = grab(view)
        key = tuple(sorted(state.items()))
        # the built-in Surface LIC's first renders differ from its later ones (its own start-up,
        # not ours): its frames are compared from the second period on
        start = PERIOD if REPS[state["rep"]] == "Surface LIC" else 0
        if frame < start:
            pass
        elif frame < start + PERIOD:
            # (on disk: images kept in memory would grow the root's resident size being measured)
            if key not in first:
                first[key] = (frame, os.path.join(args.outdir, "first_%03d.npy" % frame))
                np.save(first[key][1], img.astype(np.uint8))
        elif key in first:
            f0, path = first[key]
            ref = np.load(path)
            st = pic.compare(img, ref.astype(np.int32))
            row["within1"] = st.get("within1", 0.0) if st.get("ok_shape") else 0.0
            if row["within1"] < worst["within1"]:
                worst = {"within1": row["within1"], "frame": frame, "max": st.get("max"),
                         "first": f0, "state": dict(state)}
                np.save(os.path.join(args.outdir, "worst_frame.npy"), img)
                np.save(os.path.join(args.outdir, "worst_first.npy"), ref)
        else:
            failures.append("frame %d: a state not seen in the first %d frames" % (frame, PERIOD))
    if frame == args.warmup and root:
        gl_at_warmup = gl_objects(view)
    series_out.append(row)
elapsed = time.perf_counter() - t0
gl_at_end = gl_objects(view) if root else None

# every rank's series to the root through files (plain, no proxies)
with open(os.path.join(args.outdir, "soak_rank%d.json" % rank), "w") as f:
    json.dump(series_out, f)
comm.Barrier()
if root:
    ranks_series = []
    for r in range(ranks):
        with open(os.path.join(args.outdir, "soak_rank%d.json" % r)) as f:
            ranks_series.append(json.load(f))
    results = []
    compared = [row for row in series_out if "within1" in row]
    results.append(("every frame from %d on equals its state's first frame (100%% within 1/255)"
                    % PERIOD, len(compared) > 0 and worst["within1"] >= 1.0,
                    "%d frames compared; worst %.6f at frame %d (max %s)" % (
                        len(compared), worst["within1"], worst["frame"], worst["max"])))
    table = []
    window = max(1, min(50, (args.frames - args.warmup) // 3))
    for r, rs in enumerate(ranks_series):
        # medians over 50-frame windows: the allocator moves the resident size by a percent or
        # two from frame to frame
        w, last = rs[args.warmup], rs[-1]
        w_rss = float(np.median([row["rss"] for row in rs[args.warmup:args.warmup + window]]))
        e_rss = float(np.median([row["rss"] for row in rs[-window:]]))
        growth = (e_rss - w_rss) / max(w_rss, 1)
        table.append((r, w_rss, e_rss, growth, w["fds"], last["fds"]))
        results.append((
            "rank %d: resident memory growth after frame %d under %g%%" % (
                r, args.warmup, 100 * args.rss_bound), growth < args.rss_bound,
            "median %.1f -> %.1f MiB (%+.3f%%; %d-frame windows)" % (
                w_rss / 2**20, e_rss / 2**20, 100 * growth, window)))
        results.append(("rank %d: open file descriptors unchanged" % r, last["fds"] == w["fds"],
                         "%d -> %d" % (w["fds"], last["fds"])))
    results.append(("root: GL objects at the end as after the warm-up",
                    gl_at_end == gl_at_warmup, "%s -> %s" % (gl_at_warmup, gl_at_end)))
    results.append(("no frame failed", not failures, "; ".join(failures[:3])))
    print("\n%d frames at %d ranks in %.1f s (%.3f s a frame)" % (
        args.frames, ranks, elapsed, elapsed / max(args.frames, 1)))
    print("rank  RSS from %d (MiB)  RSS at end (MiB)  growth   fds@%d  fds@end" % (
        args.warmup, args.warmup))
    for r, a, b, g, fa, fb in table:
        print("%4d  %17.1f  %16.1f  %+.3f%%  %6d  %7d" % (r, a / 2**20, b / 2**20, 100 * g,
                                                         fa, fb))
    with open(os.path.join(args.outdir, "soak.json"), "w") as f:
        json.dump({"frames": args.frames, "ranks": ranks, "warmup": args.warmup,
                   "seconds": elapsed, "worst": worst, "gl_warmup": gl_at_warmup,
                   "gl_end": gl_at_end, "failures": failures,
                   "rss": [[row["rss"] for row in rs] for rs in ranks_series],
                   "fds": [[row["fds"] for row in rs] for rs in ranks_series],
                   "within1": [row.get("within1") for row in series_out]}, f)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 3.2))
        for r, rs in enumerate(ranks_series):
            ax.plot([row["rss"] / 2**20 for row in rs], label="rank %d" % r)
        ax.axvline(args.warmup, color="grey", lw=0.8, ls="--")
        ax.set_xlabel("frame")
        ax.set_ylabel("resident memory (MiB)")
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(args.outdir, "soak.png"), dpi=90)
    except ImportError:
        print("(matplotlib missing: no plot)")
    pic.report_results(results, os.path.join(args.outdir, "soak.ok"), "soak")
