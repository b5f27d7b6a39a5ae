"""The same display as "Surface", the built-in "Surface LIC" and "Parallel Surface LIC" (ours),
for looking at them side by side (scripts/bench side-by-side runs it at 1 and 3 ranks and composes).

    [mpirun -np N] pvbatch [--symmetric] side_by_side.py PLUGIN OUTDIR [Name=Value ...]

The slice of the tests (psl_pv_scene.build_slice_scene) coloured by RTData, 500x500, FXAA off.
Name=Value pairs (Python literals, e.g. NumberOfSteps=20 ColorMode='Multiply') are set on the
display while it shows each LIC representation, where the representation has the property;
the names it lacks are listed. Writes OUTDIR/{surface,builtin,ours}_npN.png (root only)."""
import ast
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403

import psl_pv_scene

plugin, outdir = sys.argv[1], sys.argv[2]
settings = {}
for arg in sys.argv[3:]:
    name, _, value = arg.partition("=")
    try:
        settings[name] = ast.literal_eval(value)
    except (ValueError, SyntaxError):
        settings[name] = value
root, ranks = psl_pv_scene.start(plugin, outdir)
GetSettingsProxy("RenderViewSettings").UseFXAA = 0
psl_pv_scene.SIZE = [500, 500]
view = CreateView("RenderView")
sl, disp = psl_pv_scene.build_slice_scene(view, "Surface")
ColorBy(disp, ("POINTS", "RTData"))
lut = GetColorTransferFunction("RTData")
lut.RescaleTransferFunction(60.0, 280.0)
for tag, rep in (("surface", "Surface"), ("builtin", "Surface LIC"),
                 ("ours", "Parallel Surface LIC")):
    disp.Representation = rep
    missing = []
    if rep != "Surface":
        for name, value in settings.items():
            if disp.GetProperty(name) is None:
                missing.append(name)
            else:
                disp.SetPropertyWithName(name, value)
    path = psl_pv_scene.screenshot(view, outdir, "%s_np%d" % (tag, ranks))
    if root:
        print("%s (%s): %s%s" % (rep, tag, path,
                                 "; lacks " + ", ".join(missing) if missing else ""))
