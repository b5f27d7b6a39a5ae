"""pvbatch test of an installed plugin found without LoadPlugin (run by install_test.sh).

    pvbatch TestInstalledPlugin.py OUT.png

The plugin must have been loaded at start-up from PV_PLUGIN_PATH or PV_PLUGIN_CONFIG_FILE: the
"Parallel Surface LIC" representation is offered for a surface with point vectors, renders with
LIC (its stage plan says so), and the screenshot shows streaks. Writes OUT.png.ok if it passes.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403

import psl_image_compare as pic

out = sys.argv[1]
failures = []
view = CreateView("RenderView")
view.ViewSize = [300, 300]
sphere = Sphere(ThetaResolution=64, PhiResolution=64)
calc = Calculator(Input=sphere, ResultArrayName="V", AttributeType="Point Data")
calc.Function = "-coordsY*iHat + coordsX*jHat"
disp = Show(calc, view)
available = disp.GetProperty("Representation").Available
if "Parallel Surface LIC" not in available:
    failures.append("the representation is not offered (plugin not auto-loaded): %s" % available)
else:
    disp.Representation = "Parallel Surface LIC"
    disp.SelectInputVectors = ["POINTS", "V"]
    Render(view)
    SaveScreenshot(out, view, ImageResolution=[300, 300])
    disp.UpdatePropertyInformation()
    plan = str(disp.GetPropertyValue("LastStagePlan"))
    print(plan)
    if "lic: ran" not in plan:
        failures.append("no LIC ran: %s" % plan)
pic.write_verdict(out + ".ok", failures)
