"""The tests' slice with REPRESENTATION, our plugin loaded, rendered once and saved.

    mpirun -np N pvbatch [--symmetric] refused_x_lic.py PLUGIN OUTDIR NAME [REPRESENTATION]

Run by Testing/Repro/refused_x.sh (mode plugin) with one rank's X display test refused (the
LD_PRELOAD shim) and no --disable-xdisplay-test: the plugin's initializer (vtkPSLPluginStartup)
skips the test on every rank, so the render returns instead of deadlocking. Writes
OUTDIR/NAME.png and OUTDIR/NAME.ok (rank 0) when it returns.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from paraview.simple import CreateView  # noqa: E402

import psl_pv_scene  # noqa: E402

plugin, outdir, name = sys.argv[1:4]
representation = sys.argv[4] if len(sys.argv) > 4 else "Parallel Surface LIC"
root, ranks = psl_pv_scene.start(plugin, outdir)
view = CreateView("RenderView")
psl_pv_scene.build_slice_scene(view, representation)
psl_pv_scene.screenshot(view, outdir, name)
if root:
    open(os.path.join(outdir, name + ".ok"), "w").close()
