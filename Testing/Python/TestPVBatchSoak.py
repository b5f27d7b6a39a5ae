"""pvbatch soak: a long ParaView session with our representation, as a week of batch jobs has it.

    mpirun -np N pvbatch --symmetric TestPVBatchSoak.py PLUGIN OUTDIR [--frames F] [--warmup W]
                                              [--heap-bound H] [--rss-bound B]

A view with the tests' Wavelet slice and a 3-step time series (a sphere whose vectors change).
Before each frame one action, in turn: a property of the slice's display changes (NumberOfSteps
20 <-> 40), the slice's representation moves along Surface -> ours -> the built-in Surface LIC ->
ours, the sphere is hidden or shown, the view is resized (400x400 <-> 420x380), the time steps.
The actions repeat with a period of 60 frames, so from frame 60 on every frame's state was seen
in the first 60 frames. Per frame: a still render, the root's image, and on every rank the bytes
malloc has handed out and not had back (glibc's mallinfo2, every arena), Python's allocated
blocks, the resident memory (VmRSS) and the open file descriptors.

Checks (root), written to OUTDIR/soak.json (with the per-frame series) and OUTDIR/soak.ok:
- every frame from frame 60 on within 1/255 (100% of the covered pixels) of the first frame of
  the same state (the frames that show the built-in Surface LIC from frame 120 on, against
  their state's frame of the second period: the built-in's first renders differ from its later
  ones, 96% within 1/255, max 40/255, measured);
- each rank's memory compared over two whole periods of the actions, so that both windows hold
  the same states: the first period that starts at or after frame W (default 50) against the
  last whole period of the run (with 250 frames: frames 60-119 against 180-239), medians:
  malloc's live bytes and Python's blocks within H (default 1%), the resident memory within B
  (default 5%). The resident size moves by up to 3% between runs without any growth of the live
  bytes (the allocator keeping or returning freed pages), so it guards against a gross leak
  outside malloc (mapped memory, Python's arenas) while the live bytes carry the tight bound;
- each rank's open file descriptors at the end equal to their count at frame W;
- the GL objects of the root's context (textures, buffers, framebuffers, counted with glIs*
  through the first 20000 names) at the end equal to their count at frame W;
- no frame error (the pass's LastStagePlan has no "failed" line).
Prints a table; OUTDIR/soak.png plots the memory (matplotlib, when present).
"""
import argparse
import ctypes
import gc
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
ap.add_argument("--heap-bound", type=float, default=0.01,
                help="the largest growth of malloc's live bytes after the warm-up (a fraction)")
ap.add_argument("--rss-bound", type=float, default=0.05,
                help="the largest resident memory growth after the warm-up (a fraction)")
args = ap.parse_args()
PERIOD = 60
if args.frames < -(-args.warmup // PERIOD) * PERIOD + 2 * PERIOD:
    ap.error("--frames: at least two whole 60-frame periods after the warm-up are compared")
root, ranks = psl_pv_scene.start(args.plugin, args.outdir)
pm = servermanager.vtkProcessModule.GetProcessModule()
rank = pm.GetPartitionId()
comm = pm.GetGlobalController()


# what is measured per frame: (row key, label, the argument with its bound)
MEASURES = [("heap", "malloc's live bytes", "heap_bound"),
            ("pyblocks", "Python's allocated blocks", "heap_bound"),
            ("rss", "resident memory", "rss_bound")]


def memory_windows(frames, warmup):
    """The frames whose medians are compared: the first whole period of the action cycle that
    starts at or after the warm-up, and the last whole period of the run in the same phase, so
    both windows hold the same states (the resident size depends on the state shown)."""
    start = -(-warmup // PERIOD) * PERIOD
    last = start + ((frames - start) // PERIOD - 1) * PERIOD
    return (start, start + PERIOD), (last, last + PERIOD)


def resident_bytes():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    return 0


class _MallInfo2(ctypes.Structure):
    _fields_ = [(name, ctypes.c_size_t) for name in (
        "arena", "ordblks", "smblks", "hblks", "hblkhd", "usmblks", "fsmblks", "uordblks",
        "fordblks", "keepcost")]


_process = ctypes.CDLL(None)
# under AddressSanitizer (preloaded) malloc is its allocator, whose own count replaces mallinfo2's
_asan_allocated = getattr(_process, "__sanitizer_get_current_allocated_bytes", None)
if _asan_allocated is not None:
    _asan_allocated.restype = ctypes.c_size_t
_mallinfo2 = getattr(_process, "mallinfo2", None)
if _mallinfo2 is not None:
    _mallinfo2.restype = _MallInfo2


def live_heap_bytes():
    """Bytes that malloc has handed out and not had back (every arena, mmapped blocks included):
    what a leak grows, without the freed memory that the allocator keeps (glibc's mallinfo2, or
    AddressSanitizer's count when it is the allocator). 0 when neither is there."""
    if _asan_allocated is not None:
        return int(_asan_allocated())
    if _mallinfo2 is None:
        return 0
    info = _mallinfo2()
    return int(info.uordblks + info.hblkhd)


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


# the per-frame series in arrays allocated up front: a list of rows would add Python blocks
# every frame, the growth being measured
COLUMNS = ("rss", "heap", "pyblocks", "fds", "within1")
samples = np.full((args.frames, len(COLUMNS)), np.nan)
first, failures = {}, []
worst = {"within1": 1.0, "frame": -1, "max": 0}
t0 = time.perf_counter()
gl_at_warmup = None
for frame in range(args.frames):
    act(frame)
    Render(view)
    # (collected first: the cycles that Python's collector has not reached yet are not a leak)
    gc.collect()
    row = {"frame": frame, "rss": resident_bytes(), "heap": live_heap_bytes(),
           "pyblocks": sys.getallocatedblocks(), "fds": open_fds()}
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
    samples[frame] = [row.get(c, np.nan) for c in COLUMNS]
elapsed = time.perf_counter() - t0
gl_at_end = gl_objects(view) if root else None

# every rank's series to the root through files (plain, no proxies)
series_out = [{c: (None if np.isnan(v) else (float(v) if c == "within1" else int(v)))
               for c, v in zip(COLUMNS, values)} for values in samples]
for frame, row in enumerate(series_out):
    row["frame"] = frame
    if row["within1"] is None:
        del row["within1"]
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
    base, end = memory_windows(args.frames, args.warmup)
    for r, rs in enumerate(ranks_series):
        w, last = rs[args.warmup], rs[-1]
        row = {"rank": r, "fds": (w["fds"], last["fds"])}
        for key, label, bound in MEASURES:
            a = float(np.median([x[key] for x in rs[base[0]:base[1]]]))
            b = float(np.median([x[key] for x in rs[end[0]:end[1]]]))
            growth = (b - a) / max(a, 1)
            row[key] = (a, b, growth)
            scale, unit = (1.0, "") if key == "pyblocks" else (2.0**-20, " MiB")
            results.append((
                "rank %d: %s growth under %g%%" % (r, label, 100 * getattr(args, bound)),
                a > 0 and growth < getattr(args, bound),
                "median of frames %d-%d -> %d-%d: %.1f -> %.1f%s (%+.3f%%)" % (
                    base[0], base[1] - 1, end[0], end[1] - 1, a * scale, b * scale, unit,
                    100 * growth)))
        table.append(row)
        results.append(("rank %d: open file descriptors unchanged" % r, last["fds"] == w["fds"],
                         "%d -> %d" % (w["fds"], last["fds"])))
    results.append(("root: GL objects at the end as after the warm-up",
                    gl_at_end == gl_at_warmup, "%s -> %s" % (gl_at_warmup, gl_at_end)))
    results.append(("no frame failed", not failures, "; ".join(failures[:3])))
    print("\n%d frames at %d ranks in %.1f s (%.3f s a frame)" % (
        args.frames, ranks, elapsed, elapsed / max(args.frames, 1)))
    print("rank  measure          frames %d-%d  frames %d-%d   growth" % (
        base[0], base[1] - 1, end[0], end[1] - 1))
    for row in table:
        for key, label, _ in MEASURES:
            a, b, g = row[key]
            scale = 1.0 if key == "pyblocks" else 2.0**-20
            print("%4d  %-15s  %12.1f  %12.1f  %+.3f%%" % (row["rank"], key, a * scale,
                                                         b * scale, 100 * g))
        print("%4d  %-15s  %12d  %12d" % (row["rank"], "fds", row["fds"][0], row["fds"][1]))
    with open(os.path.join(args.outdir, "soak.json"), "w") as f:
        json.dump({"frames": args.frames, "ranks": ranks, "warmup": args.warmup,
                   "seconds": elapsed, "worst": worst, "gl_warmup": gl_at_warmup,
                   "gl_end": gl_at_end, "failures": failures,
                   "rss": [[row["rss"] for row in rs] for rs in ranks_series],
                   "heap": [[row["heap"] for row in rs] for rs in ranks_series],
                   "pyblocks": [[row["pyblocks"] for row in rs] for rs in ranks_series],
                   "windows": [base, end],
                   "fds": [[row["fds"] for row in rs] for rs in ranks_series],
                   "within1": [row.get("within1") for row in series_out]}, f)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(2, 1, figsize=(7, 4.8), sharex=True)
        for ax, key, label in ((axes[0], "rss", "resident (MiB)"),
                               (axes[1], "heap", "malloc's live bytes (MiB)")):
            for r, rs in enumerate(ranks_series):
                ax.plot([row[key] / 2**20 for row in rs], lw=0.8, label="rank %d" % r)
            for a, b in (base, end):
                ax.axvspan(a, b, color="grey", alpha=0.15, lw=0)
            ax.set_ylabel(label)
            ax.legend(fontsize=7)
        axes[0].set_title("shaded: the two periods compared", fontsize=8)
        axes[1].set_xlabel("frame")
        fig.tight_layout()
        fig.savefig(os.path.join(args.outdir, "soak.png"), dpi=90)
    except ImportError:
        print("(matplotlib missing: no plot)")
    pic.report_results(results, os.path.join(args.outdir, "soak.ok"), "soak")
