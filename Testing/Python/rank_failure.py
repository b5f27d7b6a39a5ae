"""A rank that fails in a pvbatch job (docs/reliability.md, "A rank that fails"); not a test.

    mpirun -np 3 pvbatch --symmetric rank_failure.py PLUGIN raise|kill [--abort-hook]

Every rank renders the tests' slice with our representation; after its third frame rank 1
raises a Python error (raise) or kills itself with SIGKILL (kill), the others go on rendering.
--abort-hook installs the sys.excepthook that calls MPI_Abort (mpi4py), the workaround for the
hang of "raise". Time the job with `time mpirun ...`.
"""
import os
import signal
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

import psl_pv_scene

plugin, mode = sys.argv[1], sys.argv[2]
if "--abort-hook" in sys.argv:
    def _abort_on_error(kind, value, tb):
        sys.__excepthook__(kind, value, tb)
        from mpi4py import MPI
        MPI.COMM_WORLD.Abort(1)
    sys.excepthook = _abort_on_error
root, ranks = psl_pv_scene.start(plugin)
rank = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()
view = CreateView("RenderView")
sl, disp = psl_pv_scene.build_slice_scene(view)
t0 = time.time()
for frame in range(40):
    if frame == 3 and rank == 1:
        print("rank 1: failing now (%s) at %.1f s" % (mode, time.time() - t0), flush=True)
        if mode == "raise":
            raise RuntimeError("a Python error on rank 1")
        os.kill(os.getpid(), signal.SIGKILL)
    disp.NumberOfSteps = 20 + frame % 2
    Render(view)
    print("rank %d frame %d at %.1f s" % (rank, frame, time.time() - t0), flush=True)
