"""pvbatch test: bad input to the "Parallel Surface LIC" representation never crashes or hangs.

    [mpirun -np N] pvbatch [--symmetric] TestPVBatchBadInput.py PLUGIN OUT.png

The shared test scene (psl_pv_scene.py: the teapot in pieces on every rank, a swirl of point
vectors) rendered with, in turn: a vector array that does not exist, vectors given as cell data,
vectors with NaN and Inf components, absurd parameters (10^5 steps, a negative step size, a
down-sampling factor of 64, a minimum stripe height taller than the view), absurd values of the
built-in's controls (NoiseTextureSize 0 and 10^6, a NoiseGrainSize larger than the view,
AntiAlias 100, MaskThreshold NaN, a mask array that is missing or has 3 components: each warned
about by every rank, clamped or replaced), a 7x3 view, and an
input that is empty on every rank. Every frame must complete (ctest's time-out catches a hang); the
surface must still be drawn where it has points (at least 90% of the good LIC image's covered
pixels, a plain surface where the vectors are unusable); the empty input leaves only the
background. The root writes OUT.png.ok if every check passes.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

import psl_image_compare as pic
import psl_pv_scene

plugin, out = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False)
pm = servermanager.vtkProcessModule.GetProcessModule()
root = pm.GetPartitionId() == 0
view = CreateView("RenderView")
calc, disp = psl_pv_scene.build_scene(view, with_sphere=False)
failures = []


def shot(name, size=None):
    path = out.replace(".png", "_%s.png" % name)
    Render(view)
    SaveScreenshot(path, view, ImageResolution=size or psl_pv_scene.SIZE)
    return path


def covered(path):
    """Covered pixels of a screenshot (the root writes and checks them; -1 elsewhere)."""
    if not root:
        return -1
    img = pic.read_png(path)
    return int((img.max(axis=2) > 0).sum())


good = covered(shot("good"))
if root:
    print("good LIC image: %d covered pixels" % good)


def expect_surface(name, path):
    if not root:
        return
    c = covered(path)
    ok = c >= 0.9 * good
    print("%s: %d covered pixels (good image %d) %s" % (name, c, good, "PASS" if ok else "FAIL"))
    if not ok:
        failures.append("%s: the surface is not drawn (%d of %d pixels)" % (name, c, good))


# a vector array that does not exist
disp.SelectInputVectors = ["POINTS", "NoSuchArray"]
expect_surface("missing vector array", shot("missing"))

# vectors as cell data
cells = Calculator(Input=calc, ResultArrayName="VC", AttributeType="Cell Data")
cells.Function = "iHat + jHat"
cdisp = Show(cells, view)
Hide(calc, view)
cdisp.Representation = "Parallel Surface LIC"
cdisp.ColorArrayName = ["POINTS", ""]
cdisp.SelectInputVectors = ["CELLS", "VC"]
expect_surface("cell-data vectors", shot("cells"))
Hide(cells, view)

# NaN and Inf components (0/0 and 1/0 on parts of the surface)
bad = Calculator(Input=calc, ResultArrayName="VB", AttributeType="Point Data")
bad.Function = "(coordsX > 0) * (coordsY - coordsY) / (coordsY - coordsY) * iHat + " \
               "(coordsY > 0) / (coordsX - coordsX) * jHat + kHat"
bdisp = Show(bad, view)
bdisp.Representation = "Parallel Surface LIC"
bdisp.ColorArrayName = ["POINTS", ""]
bdisp.SelectInputVectors = ["POINTS", "VB"]
expect_surface("NaN and Inf vectors", shot("naninf"))

# absurd parameters
bdisp.SelectInputVectors = ["POINTS", "V"]
Hide(bad, view)
Show(calc, view)
disp.SelectInputVectors = ["POINTS", "V"]
disp.NumberOfSteps = 100000
disp.StepSize = -1.0
disp.PixelCountFactor = 64
disp.MinimumStripeHeight = 4096
expect_surface("absurd parameters", shot("params"))
disp.NumberOfSteps = 40
disp.StepSize = 0.25
disp.PixelCountFactor = 8
disp.MinimumStripeHeight = 8

# absurd values of the built-in's LIC controls: a clear warning from every rank (LastWarning names
# each rank's), a clamped value and a sane image
ranks = pm.GetNumberOfLocalPartitions()
for name, value, said, first in (
        ("NoiseTextureSize", 0, "NoiseTextureSize 0 is outside", {}),
        ("NoiseTextureSize", 1000000, "NoiseTextureSize 1000000 is outside", {}),
        ("NoiseGrainSize", 100000, "NoiseGrainSize 100000 is outside", {}),
        ("NoiseGrainSize", 1000, "larger than the view", {"NoiseTextureSize": 4096}),
        ("AntiAlias", 100, "AntiAlias 100 is more than 16", {}),
        ("MaskThreshold", float("nan"), "is not a finite number; using 0", {}),
        ("PSLSelectMaskArray", ["POINTS", "NoSuchMask"], "it has no point array 'NoSuchMask'",
         {"PSLMasking": "Mask Array"}),
        ("PSLSelectMaskArray", ["POINTS", "V"], "'V' has 3 components, not 1",
         {"PSLMasking": "Mask Array"})):
    disp.GenerateNoiseTexture = 1
    for k, v in first.items():
        disp.SetPropertyWithName(k, v)
    disp.SetPropertyWithName(name, value)
    path = shot(("%s_%s" % (name, value)).translate(str.maketrans("", "", "[]' ,\"")))
    disp.UpdatePropertyInformation()
    warning = disp.GetPropertyValue("LastWarning")
    seen = warning.count(said)
    expect_surface("%s %s" % (name, value), path)
    if root:
        ok = seen >= ranks
        print("%s %s: warned by %d of %d rank(s) %s" % (name, value, seen, ranks,
                                                         "PASS" if ok else "FAIL"))
        if not ok:
            failures.append("%s %s: %d of %d ranks warned (%r)" % (name, value, seen, ranks,
                                                                   warning[:200]))
    disp.NoiseTextureSize = 128
    disp.NoiseGrainSize = 2
    disp.AntiAlias = 0
    disp.MaskThreshold = 0.0
    disp.PSLMasking = "Vector Magnitude"
    disp.GenerateNoiseTexture = 0

# a tiny view
tiny = shot("tiny", [7, 3])
if root:
    print("7x3 view: rendered")

# an input that is empty on every rank
empty = Threshold(Input=calc, Scalars=["POINTS", "V"])
empty.LowerThreshold = 1e30
empty.UpperThreshold = 2e30
edisp = Show(empty, view)
Hide(calc, view)
edisp.Representation = "Parallel Surface LIC"
edisp.ColorArrayName = ["POINTS", ""]
edisp.SelectInputVectors = ["POINTS", "V"]
e = covered(shot("empty"))
if root:
    print("empty input on every rank: %d covered pixels %s" % (e, "PASS" if e == 0 else "FAIL"))
    if e != 0:
        failures.append("empty input: %d pixels drawn" % e)

# and a good frame again
Hide(empty, view)
Show(calc, view)
again = covered(shot("again"))
if root and again < 0.9 * good:
    failures.append("the good scene after the bad input: %d of %d pixels" % (again, good))

if root:
    for f in failures:
        print("FAIL: " + f)
    # the verdict is a file: sys.exit() in pvbatch crashes ParaView 5.11's view teardown
    if os.path.exists(out + ".ok"):
        os.remove(out + ".ok")
    if not failures:
        with open(out + ".ok", "w") as f:
            f.write("ok\n")
    print("RESULT: " + ("PASS" if not failures else "FAIL"))
