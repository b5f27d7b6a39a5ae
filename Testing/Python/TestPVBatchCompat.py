"""pvbatch test: a script written for the built-in "Surface LIC", run on "Parallel Surface LIC".

    [mpirun -np N] pvbatch [--symmetric] TestPVBatchCompat.py PLUGIN OUTDIR

The script sets the built-in's properties by their names (disp.X = value), as a script or a
state file written for the built-in does; only the representation's name changes. For each
property of the table below (the built-in's controls that ours implements): setting it reaches
ours (the property of our sub-representation that ParaView links to the built-in's, exposed as
PSL<name>, takes the value: no unknown or unlinked property), and the image changes against the frame before it
(at least 1% of the covered pixels by more than 2/255). Properties that depend on another are set
in that context (MapModeBias under ColorMode Multiply, the noise controls with
GenerateNoiseTexture on, the contrast factors with their contrast mode), each on a new display.
UseLICForLOD is checked on interactive renders (psl_pv_scene.interactive_shot: an LOD render, as
a mouse drag makes): off, the surface is drawn plain and the stage plan says so; on, the LIC is
drawn, so the interactive image changes.
Writes OUTDIR/compat.ok only if every check passes.

Under the LIC contrast stretch a change of the noise's range is undone by the stretch: the pass
says so (LastWarning, and a "settings" line of LastStagePlan), checked last. Ours beyond the
built-in: masking by a point array (PSLMasking, PSLSelectMaskArray: "Masking" and
"SelectMaskArray" are the 3D Glyphs representation's names), and a missing mask array warned
about.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403

import psl_image_compare as pic
import psl_pv_scene

plugin, outdir = sys.argv[1], sys.argv[2]
root, ranks = psl_pv_scene.start(plugin, outdir)
GetSettingsProxy("RenderViewSettings").UseFXAA = 0
view = CreateView("RenderView")
sl, disp = psl_pv_scene.build_slice_scene(view)
ColorBy(disp, ("POINTS", "RTData"))
GetColorTransferFunction("RTData").RescaleTransferFunction(60.0, 280.0)

# (name, value different from ParaView's default, context: settings made first, restored after)
TABLE = [
    ("NumberOfSteps", 12, {}),
    ("StepSize", 0.6, {}),
    ("NormalizeVectors", 0, {}),
    ("LICIntensity", 0.4, {}),
    ("EnhancedLIC", 0, {}),
    ("ColorMode", "Multiply", {}),
    ("MapModeBias", 0.2, {"ColorMode": "Multiply"}),
    ("EnhanceContrast", "LIC and Color", {}),
    ("LowLICContrastEnhancementFactor", 0.2, {"EnhanceContrast": "LIC Only"}),
    ("HighLICContrastEnhancementFactor", 0.2, {"EnhanceContrast": "LIC Only"}),
    ("LowColorContrastEnhancementFactor", 0.2, {"EnhanceContrast": "Color Only"}),
    ("HighColorContrastEnhancementFactor", 0.2, {"EnhanceContrast": "Color Only"}),
    ("AntiAlias", 2, {}),
    ("GenerateNoiseTexture", 1, {}),
    ("NoiseType", "Perlin", {"GenerateNoiseTexture": 1}),
    ("NoiseTextureSize", 32, {"GenerateNoiseTexture": 1}),
    ("NoiseGrainSize", 4, {"GenerateNoiseTexture": 1}),
    # (the range with the single pass: the enhanced LIC's stretch of its first pass undoes a
    # linear change of the noise, as the built-in's does, and the pass says so, see below)
    ("MinNoiseValue", 0.4, {"GenerateNoiseTexture": 1, "EnhancedLIC": 0}),
    ("MaxNoiseValue", 0.5, {"GenerateNoiseTexture": 1, "EnhancedLIC": 0}),
    ("NumberOfNoiseLevels", 3, {"GenerateNoiseTexture": 1}),
    ("ImpulseNoiseProbability", 0.2, {"GenerateNoiseTexture": 1}),
    ("ImpulseNoiseBackgroundValue", 0.6,
     {"GenerateNoiseTexture": 1, "ImpulseNoiseProbability": 0.5}),
    ("NoiseGeneratorSeed", 7, {}),
    # masking: the slice's swirl has magnitudes from 0 at the centre to about 60 at the corners
    ("MaskThreshold", 20.0, {"MaskIntensity": 1.0}),
    ("MaskIntensity", 0.8, {"MaskThreshold": 20.0}),
    ("MaskColor", [1.0, 0.0, 0.0], {"MaskThreshold": 20.0, "MaskIntensity": 1.0}),
    ("MaskOnSurface", 0, {"MaskThreshold": 40.0, "MaskIntensity": 1.0}),
]


def ours_value(name):
    # our sub-representation's property of that name, exposed with a "PSL" prefix (the built-in
    # exposes the name itself)
    p = disp.SMProxy.GetProperty("PSL" + name)
    if p is None:
        return None
    return [p.GetElement(i) for i in range(p.GetNumberOfElements())]


def builtin_value(name):
    p = disp.SMProxy.GetProperty(name)
    return [p.GetElement(i) for i in range(p.GetNumberOfElements())]


count = [0]


def shot():
    count[0] += 1
    return pic.read_png(psl_pv_scene.screenshot(view, outdir, "compat_%02d" % count[0]))


def changed(a, b):
    cov = (a.max(axis=2) > 0) | (b.max(axis=2) > 0)
    import numpy as np
    d = np.abs(a - b).max(axis=2)[cov]
    return float((d > 2).mean()) if d.size else 0.0


def fresh_display():
    """A new display of the slice as ours, coloured by RTData: every property at its default."""
    global disp
    Delete(disp)
    disp = Show(sl, view)
    disp.Representation = "Parallel Surface LIC"
    disp.SelectInputVectors = ["POINTS", "V"]
    ColorBy(disp, ("POINTS", "RTData"))


checks = []
for name, value, context in TABLE:
    fresh_display()
    for k, v in context.items():
        disp.SetPropertyWithName(k, v)
    before = shot()
    disp.SetPropertyWithName(name, value)
    linked = ours_value(name)
    after = shot()
    frac = changed(before, after)
    ok = linked is not None and linked == builtin_value(name) and frac >= 0.01
    checks.append(("%s = %r (after %s)" % (name, value, context or "defaults"), ok,
                   "ours %s, built-in %s, %.1f%% of covered pixels changed" % (
                       linked, builtin_value(name), 100 * frac)))
# UseLICForLOD: its effect is on interactive (LOD) renders
fresh_display()
before = psl_pv_scene.interactive_shot(view)
disp.UpdatePropertyInformation()
plain = "UseLICForLOD off: the LIC props are drawn as plain surfaces" in disp.GetPropertyValue(
    "LastStagePlan")
disp.UseLICForLOD = 1
after = psl_pv_scene.interactive_shot(view)
disp.UpdatePropertyInformation()
lic = "lic: ran" in disp.GetPropertyValue("LastStagePlan")
frac = changed(before, after)
view.LODThreshold = 20.0  # ParaView's default again
checks.append(("UseLICForLOD = 1 (interactive render)",
               ours_value("UseLICForLOD") == [1] and plain and lic and frac >= 0.01,
               "ours %s, plain surface before: %s, LIC after: %s, %.1f%% of covered pixels "
               "changed" % (ours_value("UseLICForLOD"), plain, lic, 100 * frac)))

# ours beyond the built-in: masking by a point array (RTData <= 150 in red), and a missing one
# (masked by the vectors instead, with a warning on every rank)
fresh_display()
before = shot()
disp.MaskThreshold = 150.0
disp.MaskIntensity = 1.0
disp.MaskColor = [1.0, 0.0, 0.0]
disp.PSLMasking = "Mask Array"
disp.PSLSelectMaskArray = ["POINTS", "RTData"]
by_array = shot()
frac = changed(before, by_array)
checks.append(("Masking by the point array RTData (<= 150)", frac >= 0.05,
               "%.1f%% of covered pixels changed" % (100 * frac)))
disp.PSLSelectMaskArray = ["POINTS", "NoSuchArray"]
Render(view)
disp.UpdatePropertyInformation()
warning = disp.GetPropertyValue("LastWarning")
# (ranks whose piece of the slice is empty have nothing to mask; psl.pv.pvbatch.np3.badinput
# checks every rank's warning on a surface that every rank holds a piece of)
checks.append(("Masking by a missing array: warned",
               warning.count("it has no point array 'NoSuchArray'") >= 1,
               "warning %r" % warning.strip()[:90]))

# a setting without an effect in this configuration is named in the warning and the plan
fresh_display()
disp.GenerateNoiseTexture = 1
disp.EnhanceContrast = "LIC Only"
disp.MaxNoiseValue = 0.5
plan, warning = psl_pv_scene.render_report(view, disp)
checks.append(("MaxNoiseValue under the LIC stretch: warned, in the stage plan",
               "no visible effect under the LIC contrast stretch" in warning and
               "settings: no effect: Min/MaxNoiseValue" in plan,
               "warning %r" % warning.strip()[:90]))
if root:
    pic.report_results(checks, os.path.join(outdir, "compat.ok"),
                       " (%d properties, %d rank(s))" % (len(TABLE), ranks))
