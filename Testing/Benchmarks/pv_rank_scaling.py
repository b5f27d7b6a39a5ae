"""ParaView at N ranks (issue 16, part 4): one representation, one rank count per run.

    LD_PRELOAD=libpsl_mpi_meter.so LP_NUM_THREADS=1 mpirun -np N pvbatch --symmetric \\
        pv_rank_scaling.py PLUGIN OUTDIR --only ours|builtin [--frames 12] [--warmup 2]
        [--sizes 800x800,1920x1080] [--resolution 128] [--tag T] [--ok FILE]

The scene: the plugin's teapot at Resolution 128 (32 Bezier patches of 128 x 128 quads, two
triangles each: 1,048,576 triangles, ~0.53M points), its patches split among the ranks in
contiguous blocks, with the swirling point vectors of the test scene (a Calculator), shown by
the representation alone (no other geometry), the camera turning 10 degrees a frame. Ours and
the built-in at equal settings: RK4, 40 steps of 0.25 px each way (the built-in's step scaled by
1/sqrt(2) for its pixel convention), single pass, no contrast enhancement, normalised vectors;
ours with distributed surfaces.

Every rank writes OUTDIR/<tag>_np<N>_rank<r>.json with, per view size and frame: the wall time
of Render(), the process CPU time (time.process_time: every thread of the rank, llvmpipe's
rasteriser included), psl_mpi_meter's counters (the CPU and wall time inside MPI calls, the bytes
sent, IceT's own CPU time inside icetDrawFrame, the CPU time and bytes of glReadPixels by
ParaView/IceT and by the pass; all zero when the meter is not preloaded, which the report
rejects), and IceT's own timers of that frame (ParaView's vtkTimerLog events ICET_*_TIME). The root adds the pass's frame
summary (ours) and the image of the start view.
"""
import argparse
import ctypes
import json
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
from vtkmodules.vtkCommonSystem import vtkTimerLog

import psl_pv_scene

ap = argparse.ArgumentParser()
ap.add_argument("plugin")
ap.add_argument("out")
ap.add_argument("--only", choices=["ours", "builtin"], required=True)
ap.add_argument("--frames", type=int, default=12)
ap.add_argument("--warmup", type=int, default=2)
ap.add_argument("--sizes", default="800x800,1920x1080")
ap.add_argument("--resolution", type=int, default=128)
ap.add_argument("--tag", default="run")
ap.add_argument("--ok", help="the root writes this file when every view size is done "
                "(the verdict of Testing/Python/retry_x_race.sh)")
args = ap.parse_args()

pm = servermanager.vtkProcessModule.GetProcessModule()
ranks = pm.GetNumberOfLocalPartitions()
rank = pm.GetPartitionId()
LoadPlugin(args.plugin, remote=False)


METER_KEYS = ["mpi_cpu_s", "mpi_wall_s", "bytes_sent", "mpi_calls", "icet_cpu_s", "icet_frames",
              "read_icet_cpu_s", "read_icet_bytes", "read_other_cpu_s", "read_other_bytes"]


def meter():
    """psl_mpi_meter's counters by name (all zero when it is not preloaded)."""
    lib = ctypes.CDLL(None)
    try:
        read, count = lib.psl_mpi_meter_read, lib.psl_mpi_meter_count()
    except AttributeError:
        return dict.fromkeys(METER_KEYS, 0.0)
    out = (ctypes.c_double * count)()
    read(out)
    return dict(zip(METER_KEYS, list(out)))


def icet_events():
    """The ICET_* timer events logged since the last call, summed by name (seconds)."""
    sums = {}
    for i in range(vtkTimerLog.GetNumberOfEvents()):
        name = vtkTimerLog.GetEventString(i) or ""
        if name.startswith("ICET_"):
            sums[name] = sums.get(name, 0.0) + vtkTimerLog.GetEventWallTime(i)
    vtkTimerLog.ResetLog()
    return sums


vtkTimerLog.SetMaxEntries(10000)
vtkTimerLog.LoggingOn()

view = CreateView("RenderView")
psl_pv_scene.SIZE = [800, 800]
import paraview.simple as pvs
teapot = pvs.TeapotPSL(Resolution=args.resolution)
calc = Calculator(Input=teapot, ResultArrayName="V", AttributeType="Point Data")
calc.Function = "-coordsY*iHat + coordsX*jHat + (0.6 + 0.3*sin(3*coordsZ))*kHat"
disp = Show(calc, view)
disp.Representation = {"ours": "Parallel Surface LIC", "builtin": "Surface LIC"}[args.only]
disp.ColorArrayName = ["POINTS", ""]
disp.AmbientColor = [0.75, 0.8, 0.9]
disp.DiffuseColor = [0.75, 0.8, 0.9]
disp.SelectInputVectors = ["POINTS", "V"]
psl_pv_scene.equal_settings(disp, args.only == "ours")
if args.only == "ours":
    disp.SurfaceDelivery = "Distributed"
    # each stage bracketed by glFinish, so the frame summary's per-stage CPU times are the
    # stages' own (the same measurement as Table 2.1's)
    disp.LogFrames = 1
psl_pv_scene.setup_view(view, [5.5, -7.5, 4.5], [0, 0, 1.4], [0, 0, 1])

info = calc.GetDataInformation()
result = {"rank": rank, "ranks": ranks, "representation": args.only, "frames": args.frames,
          "resolution": args.resolution, "steps": 40,
          "triangles_total": None, "points_local": None, "sizes": {}}
if rank == 0:
    # (the data information is gathered over all ranks)
    result["cells_total"] = info.GetNumberOfCells()
    result["points_total"] = info.GetNumberOfPoints()
    result["triangles_total"] = 2 * args.resolution * args.resolution * 32



def start_camera(view):
    """The start view of every size (on the camera itself: the view's camera properties do not
    see the Azimuth() calls)."""
    cam = view.GetActiveCamera()
    cam.SetPosition(5.5, -7.5, 4.5)
    cam.SetFocalPoint(0, 0, 1.4)
    cam.SetViewUp(0, 0, 1)
    return cam


for size in args.sizes.split(","):
    w, h = (int(v) for v in size.split("x"))
    view.ViewSize = [w, h]
    cam = start_camera(view)
    for f in range(args.warmup):
        Render(view)
    frames = []
    icet_events()
    for f in range(args.frames):
        cam.Azimuth(10)
        m0, c0, t0 = meter(), time.process_time(), time.perf_counter()
        Render(view)
        t1, c1, m1 = time.perf_counter(), time.process_time(), meter()
        rec = {"wall_s": t1 - t0, "cpu_s": c1 - c0, "icet": icet_events()}
        rec.update({k: m1[k] - m0[k] for k in METER_KEYS})
        if args.only == "ours" and rank == 0:
            disp.UpdatePropertyInformation()
            rec["summary"] = disp.GetPropertyValue("LastFrameSummary")
        frames.append(rec)
    start_camera(view)
    Render(view)
    SaveScreenshot(os.path.join(args.out, "%s_np%d_%s_%s.png" % (args.tag, ranks, args.only, size)),
                   view, ImageResolution=[w, h])
    result["sizes"][size] = frames

with open(os.path.join(args.out, "%s_np%d_%s_rank%d.json" % (args.tag, ranks, args.only, rank)),
          "w") as f:
    json.dump(result, f)
if rank == 0:
    for size, frames in result["sizes"].items():
        s = sorted(fr["wall_s"] for fr in frames)
        print("%d rank(s) %s %s: median wall frame %.1f ms" % (ranks, args.only, size,
                                                               1e3 * s[len(s) // 2]))
    if args.ok:
        open(args.ok, "w").close()
