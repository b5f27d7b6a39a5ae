"""ParaView 5.11 alone (no plugin): a sphere shown with the Surface representation, rendered once.

    mpirun -np 2 pvbatch --symmetric xdisplay_hang.py OUTDIR

Run by scripts/repro-paraview-hang and Testing/Repro/refused_x.sh with an LD_PRELOAD shim that
refuses the X connection of one rank's X display test. That rank then turns remote rendering off
for itself alone and gathers the sphere to rank 0 while the others render: the first Render()
never returns (docs/reliability.md, "The hang's cause"). Writes OUTDIR/render.ok on rank 0 when
it returns.
"""
import os
import sys

from paraview import servermanager
from paraview.simple import CreateView, Render, Show, Sphere

outdir = sys.argv[1]
os.makedirs(outdir, exist_ok=True)
view = CreateView("RenderView")
view.ViewSize = [300, 300]
Show(Sphere(), view)
Render(view)
if servermanager.vtkProcessModule.GetProcessModule().GetPartitionId() == 0:
    open(os.path.join(outdir, "render.ok"), "w").close()
