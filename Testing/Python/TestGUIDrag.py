"""GUI scene of the camera-drag test (gui_drag.sh): the `paraview` client, connected to a
pvserver (--url), loads the plugin on both sides and shows a tilted plane with a swirl as
"Parallel Surface LIC" (PSL_GUI_REP) with InteractiveLIC PSL_GUI_INTERACTIVE (default
Progressive), the view's LOD Threshold 0
(every interactive render an LOD render) and remote rendering on the server ranks, on the tests'
black background (the analysis finds the view by it). Writes PSL_MARKER when the scene is up.
"""
import os
import sys

sys.path.insert(0, os.environ.get("PSL_TEST_DIR", os.getcwd()))
from paraview.simple import *  # noqa: F401,F403

import psl_pv_scene

LoadPlugin(os.environ["PSL_PLUGIN"], remote=True)
LoadPlugin(os.environ["PSL_PLUGIN"], remote=False)
GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0
view = GetActiveViewOrCreate("RenderView")
view.RemoteRenderThreshold = 0
# the silhouettes are compared pixel by pixel between a plain and a LIC drag: without FXAA, whose
# edge blend depends on the colours on both sides (FXAA with the LIC: TestPVBatchFXAA.py)
view.UseFXAA = 0
# a tilted quadrilateral of 8 x 8 quads with a swirl: ParaView's LOD (quadric clustering) keeps
# its straight edges, which the analysis checks every frame by
plane = Plane(Origin=[-40, -40, -8], Point1=[40, -40, 8], Point2=[-40, 40, 4], XResolution=8,
              YResolution=8)
calc = Calculator(Input=plane, ResultArrayName="V", AttributeType="Point Data")
calc.Function = "-coordsY*iHat + coordsX*jHat"
disp = Show(calc, view)
disp.Representation = os.environ.get("PSL_GUI_REP", "Parallel Surface LIC")
disp.ColorArrayName = ["POINTS", ""]
disp.SelectInputVectors = ["POINTS", "V"]
psl_pv_scene.setup_view(view, [0, -60, 130], [0, 0, 0], [0, 1, 0])
view.LODThreshold = 0.0
if disp.Representation == "Parallel Surface LIC":
    disp.InteractiveLIC = os.environ.get("PSL_GUI_INTERACTIVE", "Progressive")
    disp.LogFrames = 1
Render(view)
if os.environ.get("PSL_MARKER"):
    with open(os.environ["PSL_MARKER"], "w") as f:
        f.write("ok\n")
