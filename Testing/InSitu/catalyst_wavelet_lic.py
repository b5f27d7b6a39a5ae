# script-version: 2.0
"""A Catalyst (v2) script for ParaView's Python miniapp that shows the simulation's surface with the
"Parallel Surface LIC" representation and writes a PNG per time step.

    PSL_PLUGIN=.../ParallelSurfaceLIC.so PSL_OUTPUT_DIR=OUT \
    [mpiexec -np N] pvbatch [--symmetric] -m paraview.demos.wavelet_miniapp \
        --script catalyst_wavelet_lic.py --script-version 2 --channel input -t STEPS --size 41

The miniapp hands a distributed Wavelet (image data, the scalar RTData, which changes with the
time step) to the channel "input". This script makes point vectors from it with a Calculator (a
swirl about z plus an up-draft proportional to RTData: point-wise, so the vectors do not depend on
how the grid is split among the ranks, unlike a Gradient, which is one-sided at the pieces'
faces), takes the domain boundary (Extract Surface: the six faces of the whole extent, the same
surface on any number of ranks), and shows it in two views of the same camera and colouring
(RTData, a fixed colour range):

  OUT/lic_STEP.png      the "Parallel Surface LIC" representation (vectors "V")
  OUT/surface_STEP.png  the plain Surface representation (the checker's reference)

written by PNG extractors (one per view, triggered every time step, 400x300).

Environment:
  PSL_PLUGIN           the plugin's .so (required)
  PSL_OUTPUT_DIR       the extracts' folder (default: ./catalyst_wavelet_lic)
  PSL_VECTORS          the vectors array the LIC uses (default "V"); a name the data lacks is the
                       bad-input case: the representation warns on every rank and draws the
                       surface without LIC, the simulation goes on
  PSL_IMAGE_SIZE       WxH of the PNGs (default 400x300)
  PSL_SURFACE_VIEW     0: no Surface view and no surface_STEP.png (default 1)
  PSL_NORMALS          1: point normals on the surface (Generate Surface Normals; default 0)
  PSL_LIC_PROPERTIES   more properties of the LIC display, "Name=value;Name=value" (Python
                       literals, e.g. "BufferZoneScale=2.0;NumberOfSteps=20")
Every rank prints one line per step, "catalyst_wavelet_lic: rank R step S: LastWarning: ...",
with the representation's warning of the previous render (and after the last step in
catalyst_finalize), so that a run's log shows what each rank reported.
"""
import ast
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import catalyst
from paraview import servermanager

# the ParaView tests' helpers (Testing/Python/psl_pv_scene.py)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(
    globals().get("__file__") or catalyst.get_script_filename())), os.pardir, "Python"))
import psl_pv_scene  # noqa: E402

plugin = os.environ.get("PSL_PLUGIN")
if not plugin:
    raise RuntimeError("catalyst_wavelet_lic.py: set PSL_PLUGIN to ParallelSurfaceLIC.so")
LoadPlugin(plugin, remote=False, ns=globals())

VECTORS = os.environ.get("PSL_VECTORS", "V")
WIDTH, HEIGHT = (int(v) for v in os.environ.get("PSL_IMAGE_SIZE", "400x300").split("x"))
SURFACE_VIEW = os.environ.get("PSL_SURFACE_VIEW", "1") != "0"
DISPLAY_PROPERTIES = {}
for _item in filter(None, os.environ.get("PSL_LIC_PROPERTIES", "").split(";")):
    _name, _value = _item.split("=", 1)
    try:
        DISPLAY_PROPERTIES[_name.strip()] = ast.literal_eval(_value.strip())
    except (ValueError, SyntaxError):
        DISPLAY_PROPERTIES[_name.strip()] = _value.strip()
OUTPUT_DIR = os.path.abspath(os.environ.get("PSL_OUTPUT_DIR", "catalyst_wavelet_lic"))
# RTData spans about 30..480 over the miniapp's steps (its maximum is 255 + 200 sin(step)): one
# fixed colour range for every step and rank (no rescaling to each rank's or step's data)
RTDATA_RANGE = [40.0, 450.0]

_pm = servermanager.vtkProcessModule.GetProcessModule()
RANK = _pm.GetPartitionId()

# ---- the pipeline: the channel, vectors, the domain boundary ----
# (registrationName is the channel's name: the miniapp's --channel input)
producer = TrivialProducer(registrationName="input")
vectors = Calculator(registrationName="vectors", Input=producer)
vectors.AttributeType = "Point Data"
vectors.ResultArrayName = "V"
# a swirl about the z axis with an up-draft that follows RTData (so it changes with the step)
vectors.Function = "-coordsY*iHat + coordsX*jHat + (0.05*RTData - 6)*kHat"
boundary = ExtractSurface(registrationName="boundary", Input=vectors)
if os.environ.get("PSL_NORMALS", "0") != "0":
    # point normals on the surface (split at the cube's edges): with them the 3-rank LIC equals
    # the 1-rank one (0/255 measured); without them (the default, as the tests run) it differs
    # where the pieces' seam meets the cube's front edge
    boundary = GenerateSurfaceNormals(registrationName="normals", Input=boundary)
    boundary.FeatureAngle = 30.0

rtLUT = GetColorTransferFunction("RTData")
rtLUT.ApplyPreset("Cool to Warm", True)
rtLUT.AutomaticRescaleRangeMode = "Never"
rtLUT.RescaleTransferFunction(RTDATA_RANGE[0], RTDATA_RANGE[1])


def _make_view(representation):
    view = CreateView("RenderView")
    # the ParaView tests' view (black background without the palette, no orientation axes, a
    # 30-degree perspective camera), here a fixed camera (no reset to each rank's bounds) on three
    # faces of the cube [-20, 20]^3
    psl_pv_scene.setup_view(view, [72.0, -90.0, 66.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0])
    view.ViewSize = [WIDTH, HEIGHT]
    # the LIC's 1/255 rank independence without the view's anti-aliasing (FXAA spreads the
    # streaks' 1/255 differences; it has its own test in Testing/Python/TestPVBatchFXAA.py)
    view.UseFXAA = 0
    disp = Show(boundary, view)
    disp.Representation = representation
    ColorBy(disp, ("POINTS", "RTData"))
    disp.LookupTable = rtLUT
    disp.SetScalarBarVisibility(view, False)
    if representation == "Parallel Surface LIC":
        disp.SelectInputVectors = ["POINTS", VECTORS]
        for name, value in DISPLAY_PROPERTIES.items():
            disp.SetPropertyWithName(name, value)
    return view, disp


licView, licDisplay = _make_view("Parallel Surface LIC")
VIEWS = [licView]
licPNG = CreateExtractor("PNG", licView, registrationName="LICPNG")
licPNG.Trigger = "TimeStep"
licPNG.Trigger.Frequency = 1
licPNG.Writer.FileName = "lic_{timestep:06d}.png"
licPNG.Writer.ImageResolution = [WIDTH, HEIGHT]
if SURFACE_VIEW:
    surfaceView, surfaceDisplay = _make_view("Surface")
    VIEWS.append(surfaceView)
    surfacePNG = CreateExtractor("PNG", surfaceView, registrationName="SurfacePNG")
    surfacePNG.Trigger = "TimeStep"
    surfacePNG.Trigger.Frequency = 1
    surfacePNG.Writer.FileName = "surface_{timestep:06d}.png"
    surfacePNG.Writer.ImageResolution = [WIDTH, HEIGHT]

# ---- Catalyst options ----
options = catalyst.Options()
options.ExtractsOutputDirectory = OUTPUT_DIR
options.GlobalTrigger = "TimeStep"
options.EnableCatalystLive = 0


def _say(text):
    # straight to the process's stderr: a Catalyst script's print() output is not shown by
    # ParaView 5.11's in situ Python
    os.write(2, ("catalyst_wavelet_lic: %s\n" % text).encode())


def _report(when):
    licDisplay.UpdatePropertyInformation()
    warning = str(licDisplay.GetPropertyValue("LastWarning") or "").strip().replace("\n", " | ")
    _say("rank %d %s: LastWarning: %s" % (RANK, when, warning or "(none)"))


def catalyst_initialize():
    _say("rank %d: vectors '%s', %dx%d PNGs in %s" % (RANK, VECTORS, WIDTH, HEIGHT, OUTPUT_DIR))


def _fix_view_state():
    # set again before every step's render, as in situ ParaView 5.11 changes them after this
    # script's set-up:
    # - every rank runs this script (pvbatch --symmetric, as Catalyst in a simulation), and each
    #   rank's data information is its own piece's: the first Show with data rescales the colour
    #   map to that rank's local RTData range (different colours on every rank, 38/255 apart at
    #   3 ranks); the fixed range instead;
    # - the views' UseFXAA reads 1 again at the first step (the settings' default): off
    rtLUT.AutomaticRescaleRangeMode = "Never"
    rtLUT.RescaleTransferFunction(RTDATA_RANGE[0], RTDATA_RANGE[1])
    for view in VIEWS:
        view.UseFXAA = 0


def catalyst_execute(info):
    # (called before this step's extracts are written: the warning is the previous render's)
    _fix_view_state()
    _report("step %d (before its render)" % info.timestep)


def catalyst_finalize():
    _report("finalize (after the last render)")
    if RANK == 0:
        plan = str(licDisplay.GetPropertyValue("LastStagePlan") or "")
        _say("rank 0 stage plan of the last render:\n  " + plan.strip().replace("\n", "\n  "))

