"""GUI test: the `paraview` application loads the plugin and shows its sources.

    paraview --script=TestPluginGUI.py --exit     (with PSL_PLUGIN and PSL_OUTPUT in the environment)

Loads the plugin by path, creates the teapot and the analytic flow source, shows the teapot in the
render view, saves a screenshot to PSL_OUTPUT and checks that the teapot covers part of it.
"""
import os

from paraview.simple import *  # noqa: F401,F403

LoadPlugin(os.environ["PSL_PLUGIN"], remote=False, ns=globals())
teapot = TeapotPSL(Resolution=8)
flow = AnalyticFlowPSL(WholeExtent=[0, 15, 0, 15, 0, 15])
flow.UpdatePipeline()
view = GetActiveViewOrCreate("RenderView")
disp = Show(teapot, view)
view.Background = [0, 0, 0]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.OrientationAxesVisibility = 0
ResetCamera(view)
Render(view)
out = os.environ["PSL_OUTPUT"]
SaveScreenshot(out, view, ImageResolution=[300, 300])

from vtkmodules.vtkIOImage import vtkPNGReader
r = vtkPNGReader()
r.SetFileName(out)
r.Update()
img = r.GetOutput()
scal = img.GetPointData().GetScalars()
n = img.GetNumberOfPoints()
lit = sum(1 for i in range(n) if scal.GetComponent(i, 0) > 20)
print("GUI: teapot covers %d of %d pixels" % (lit, n))
if not (0.1 * n < lit < 0.9 * n):
    raise SystemExit("GUI test failed: teapot not visible in the screenshot")
with open(out + ".ok", "w") as f:
    f.write("ok\n")
