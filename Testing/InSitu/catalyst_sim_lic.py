# script-version: 2.0
"""The Catalyst script (v2 format) of the in situ mini-simulation (psl_insitu_sim): a slice
through the middle of the grid (the x-z plane at half the depth, between two planes of points)
shown with the "Parallel Surface LIC" representation, LIC along the point vectors "velocity",
coloured by the point scalar "temperature", one PNG per step through a PNG extractor
(OUTPUT/insitu_NNNN.png).

Environment:
  PSL_PLUGIN                   the plugin's .so (loaded on every rank); unset: already loaded
  PSL_INSITU_OUTPUT            the folder of the PNGs (default: the simulation's --output, which
                               it exports to this variable before loading the script)
  PSL_INSITU_VECTORS           the vectors array the LIC follows (default "velocity")
  PSL_INSITU_REPRESENTATION    default "Parallel Surface LIC" ("Surface" for the cost baseline)
  PSL_INSITU_ANIMATE           1: the animated LIC, its phase the simulation time divided by
                               PSL_INSITU_ANIMATION_PERIOD (default 1.0 time units)
  PSL_INSITU_SIZE              the image size, default 400x300
Each rank prints "psl_insitu_frame RANK STEP TIME PHASE WARNING" after each frame (the animated
LIC's phase from the stage plan, "-" without it, and the representation's LastWarning of that
frame: the extractor renders after catalyst_execute, so it is printed at the
next step's catalyst_execute, and the last at catalyst_finalize; the check reads them).
"""
import os
import sys

from paraview import catalyst, servermanager
from paraview.simple import *  # noqa: F401,F403

# the ParaView tests' shared helpers (Testing/Python/psl_pv_scene.py)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import psl_pv_scene  # noqa: E402

plugin = os.environ.get("PSL_PLUGIN")
if plugin:
    LoadPlugin(plugin, remote=False, ns=globals())
representation = os.environ.get("PSL_INSITU_REPRESENTATION", "Parallel Surface LIC")
vectors = os.environ.get("PSL_INSITU_VECTORS", "velocity")
animate = os.environ.get("PSL_INSITU_ANIMATE", "0") == "1"
period = float(os.environ.get("PSL_INSITU_ANIMATION_PERIOD", "1.0"))
size = [int(v) for v in os.environ.get("PSL_INSITU_SIZE", "400x300").split("x")]
output = os.environ.get("PSL_INSITU_OUTPUT", "insitu_out")
lic = representation == "Parallel Surface LIC"
rank = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()

# the simulation's channel ("input" in psl_insitu_adaptor.cxx)
producer = TrivialProducer(registrationName="input")
# the x-z plane at half the depth; the simulation's grid is x in [0, 2], y in [0, 0.25], z in
# [0, 1]: with an even number of points along y, y = 0.125 lies between two planes of points
middle = Slice(registrationName="middle", Input=producer)
middle.SliceType = "Plane"
middle.SliceType.Origin = [1.0, 0.125, 0.5]
middle.SliceType.Normal = [0.0, 1.0, 0.0]

# the ParaView tests' view (black background, no axes, a 30-degree camera), seen from -y
view = CreateView("RenderView")
psl_pv_scene.setup_view(view, [1.0, -3.0, 0.5], [1.0, 0.125, 0.5], [0.0, 0.0, 1.0])
view.ViewSize = size

display = Show(middle, view)
display.SetRepresentationType(representation)
ColorBy(display, ("POINTS", "temperature"))
lut = GetColorTransferFunction("temperature")
lut.ApplyPreset("Cool to Warm", True)
lut.AutomaticRescaleRangeMode = "Never"
lut.RescaleTransferFunction(0.0, 1.0)
if lic:
    display.SelectInputVectors = ["POINTS", vectors]
    display.NumberOfSteps = 30
    # the LIC moves only the colour's lightness: the temperature's colour map stays readable
    display.PSLColorMode = "Lightness"
    display.LICIntensity = 0.8
    if animate:
        display.AnimateLIC = 1
        display.AnimationPeriod = period

frames = CreateExtractor("PNG", view, registrationName="frames")
frames.Trigger = "TimeStep"
frames.Writer.FileName = "insitu_{timestep:04d}.png"
frames.Writer.ImageResolution = size

options = catalyst.Options()
options.GlobalTrigger = "TimeStep"
options.ExtractsOutputDirectory = output


previous = None  # the step of the last frame rendered (by the extractor, after catalyst_execute)


def report_previous_frame():
    """Print the last frame's step, time, the animated LIC's phase (from the stage plan; "-"
    without it) and the representation's LastWarning (every rank's warnings of that frame,
    gathered by the plugin)."""
    if previous is None:
        return
    warning, phase = "", "-"
    if lic:
        display.UpdatePropertyInformation()
        warning = display.GetPropertyValue("LastWarning").strip().replace("\n", " | ")
        plan = display.GetPropertyValue("LastStagePlan")
        if "animated (phase " in plan:
            phase = plan.split("animated (phase ", 1)[1].split(")", 1)[0]
    print("psl_insitu_frame %d %d %.6f %s %s" % (rank, previous[0], previous[1], phase, warning),
          flush=True)


def catalyst_execute(info):
    global previous
    report_previous_frame()
    previous = (info.timestep, info.time)
    # the view time is the simulation time (the animated LIC's phase follows it)
    view.ViewTime = info.time


def catalyst_finalize():
    report_previous_frame()
