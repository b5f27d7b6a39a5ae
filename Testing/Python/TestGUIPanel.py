"""GUI scene for the properties-panel test (gui_panel.sh): the `paraview` application loads the
plugin and shows the tests' Wavelet slice with the representation PSL_GUI_REP (default "Parallel
Surface LIC"), the slice active, so that the Properties panel shows the display's properties.
Writes PSL_MARKER when the scene is up.
"""
import os
import sys

sys.path.insert(0, os.environ.get("PSL_TEST_DIR", os.getcwd()))
from paraview.simple import *  # noqa: F401,F403

import psl_pv_scene

LoadPlugin(os.environ["PSL_PLUGIN"], remote=False)
view = GetActiveViewOrCreate("RenderView")
sl, disp = psl_pv_scene.build_slice_scene(view, os.environ.get("PSL_GUI_REP",
                                                                "Parallel Surface LIC"))
SetActiveSource(sl)
Render(view)
if os.environ.get("PSL_MARKER"):
    with open(os.environ["PSL_MARKER"], "w") as f:
        f.write("ok\n")
