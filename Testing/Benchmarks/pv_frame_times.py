"""Frame times of the "Parallel Surface LIC" representation in pvbatch (the frame-stability check of
the ParaView fidelity issue): the Wavelet slice of the tests at 800x800, N frames of a still camera.

    [mpirun -np N] pvbatch --symmetric pv_frame_times.py PLUGIN [integ=RK4] [contrast=Off|LIC_Only]
        [lb=Pixel counting|Time based|Static stripes] [lbs=LB1,LB2,...] [reps=1]
        [deliv=Distributed|Replicated] [frames=36] [log=1] [plan=1] [rep=builtin]

Runs `reps` repetitions of `frames` frames for each balancer of `lbs` (default: `lb`), interleaved
(repetition 1 of every balancer, then repetition 2, ...), in one session.

rep=builtin times ParaView's built-in "Surface LIC" instead, at the same settings where it has them
(40 steps each way; its step size 0.25/sqrt(2) is 0.25 px on a square view; EnhancedLIC off;
contrast Off or LIC Only); it has one integrator and no balancing.

Prints "times|LB|t0 t1 ..." (seconds per Render) for each run on the root; log=1 adds each frame's
per-rank work.
"""
import os
import sys
import time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'Python'))
from paraview.simple import *
from paraview import servermanager
import psl_pv_scene
LoadPlugin(sys.argv[1], remote=False)
opts = dict(a.split("=",1) for a in sys.argv[2:])
root = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId() == 0
psl_pv_scene.SIZE = [800, 800]
view = CreateView("RenderView")
if opts.get("rep") == "builtin":
    sl, disp = psl_pv_scene.build_slice_scene(view, "Surface LIC")
    disp.NumberOfSteps = 40
    disp.StepSize = 0.25 / 2 ** 0.5
    disp.EnhancedLIC = 0
    disp.EnhanceContrast = 0 if opts.get("contrast", "Off") == "Off" else 1
else:
    sl, disp = psl_pv_scene.build_slice_scene(view)
    disp.LICIntegrator = opts.get("integ", "RK4")
    disp.PSLEnhanceContrast = opts.get("contrast", "Off").replace("_", " ")
    disp.LoadBalancing = opts.get("lb", "Pixel counting")
    disp.SurfaceDelivery = opts.get("deliv", "Distributed")
lbs = opts.get("lbs", opts.get("lb", "Pixel counting")).split(",")
for rep in range(int(opts.get("reps", 1))):
    for lb in lbs:
        if opts.get("rep") != "builtin":
            disp.LoadBalancing = lb
        ts = []
        for k in range(int(opts.get("frames", 12))):
            t0 = time.time(); Render(view); ts.append(time.time() - t0)
            if root and opts.get("log"):
                disp.UpdatePropertyInformation()
                s = str(disp.GetPropertyValue("LastFrameSummary"))
                p = [l for l in str(disp.GetPropertyValue("LastStagePlan")).split("\n")
                     if "balance" in l]
                print("frame %d %.3f s | %s | %s" % (k, ts[-1], s, p[0][-60:] if p else ""))
                if opts.get("plan"):
                    print(str(disp.GetPropertyValue("LastStagePlan")))
        if root:
            print("times|%s|%s" % ("-" if opts.get("rep") == "builtin" or len(lbs) == 1 and
                                   "lbs" not in opts else lb, " ".join("%.3f" % t for t in ts)))
