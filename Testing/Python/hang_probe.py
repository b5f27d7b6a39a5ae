"""One short pvbatch session for the hang count (scripts/soak --hangs); not a test by itself.

    [mpirun -np N] pvbatch [--symmetric] hang_probe.py PLUGIN|none OUTDIR DELIVERY [REPRESENTATION]

The tests' slice with REPRESENTATION (default "Parallel Surface LIC"; "Surface" for the
comparison, the plugin loaded all the same) and a sphere with the Surface representation; six
still renders with the view resized, a property changed, the sphere hidden and shown between
them (the actions after which ParaView's delivery hang was seen). PLUGIN "none" runs it without
the plugin (REPRESENTATION must then be "Surface"): ParaView alone. Writes OUTDIR/probe.ok when
it ends. Without --symmetric only rank 0 runs this script (ParaView's default pvbatch launch).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403

import psl_pv_scene

plugin, outdir, delivery = sys.argv[1], sys.argv[2], sys.argv[3]
representation = sys.argv[4] if len(sys.argv) > 4 else "Parallel Surface LIC"
if plugin == "none":
    from paraview import servermanager
    os.makedirs(outdir, exist_ok=True)
    root = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId() == 0
else:
    root, ranks = psl_pv_scene.start(plugin, outdir)
view = CreateView("RenderView")
sl, disp = psl_pv_scene.build_slice_scene(view, representation)
if representation == "Parallel Surface LIC":
    disp.SurfaceDelivery = delivery
sphere = Sphere(Center=[12, -8, 8], Radius=14)
sdisp = Show(sphere, view)
for k in range(6):
    view.ViewSize = [[400, 400], [360, 420]][k % 2]
    if representation == "Parallel Surface LIC":
        disp.NumberOfSteps = [40, 20][k % 2]
    (Hide if k == 3 else Show)(sphere, view)
    Render(view)
if root:
    open(os.path.join(outdir, "probe.ok"), "w").close()
