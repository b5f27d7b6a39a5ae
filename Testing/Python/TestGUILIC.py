"""GUI test of the "Parallel Surface LIC" representation: the `paraview` application (under Xvfb)

    paraview --script=TestGUILIC.py --exit   (PSL_PLUGIN, PSL_OUTPUT, PSL_BASELINE in the environment)

loads the plugin, applies the representation to the shared test scene in its render view, saves
a screenshot and compares it with the baseline. Writes PSL_OUTPUT.ok only if it matches.
"""
import os
import sys

# (paraview --script runs the file without __file__: PSL_TEST_DIR says where it lives)
sys.path.insert(0, os.environ.get("PSL_TEST_DIR", os.getcwd()))
from paraview.simple import *  # noqa: F401,F403

import psl_image_compare as pic
import psl_pv_scene

out = os.environ["PSL_OUTPUT"]
if os.path.exists(out + ".ok"):
    os.remove(out + ".ok")
LoadPlugin(os.environ["PSL_PLUGIN"], remote=False)
view = GetActiveViewOrCreate("RenderView")
# the LIC's stripes bounds and baselines without FXAA (the view's FXAA has its own test,
# TestPVBatchFXAA.py: it anti-aliases the streaks too, spreading 1/255 differences)
view.UseFXAA = 0
src, disp = psl_pv_scene.build_scene(view)
Render(view)
SaveScreenshot(out, view, ImageResolution=psl_pv_scene.SIZE)
st = pic.compare(pic.read_png(out), pic.read_png(os.environ["PSL_BASELINE"]))
ok = pic.baseline_ok(st) and disp.Representation == "Parallel Surface LIC"
print("GUI: representation %s, against the baseline: %s %s" % (disp.Representation, st,
                                                              "PASS" if ok else "FAIL"))
if ok:
    with open(out + ".ok", "w") as f:
        f.write("ok\n")
