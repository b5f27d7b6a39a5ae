"""pvbatch test: the "Parallel Surface LIC" representation shows ParaView's colours and lighting.

    [mpirun -np N] pvbatch [--symmetric] TestPVBatchColors.py PLUGIN OUTDIR

For each colouring of a slice of a distributed Wavelet (point and cell scalars, a vector's
magnitude and one component, Solid Color with its own Ambient/Diffuse/Specular, scalars
interpolated before mapping on and off, MapScalars off with a direct RGB array, a log-scaled
lookup table, NaN values, a table with a single value, ParaView's light kit throughout) the same display is rendered as
"Surface" and as "Parallel Surface LIC" with LICIntensity 0 (the plain surface of the pass): at
least 99% of covered pixels within 2/255. With the LIC on (Blend, intensity 0.8) the colour under
the streaks is the lookup table's: the hue of our pixel is the Surface pixel's within 12 degrees
on 95% of the clearly coloured pixels, and the image shows streaks (neighbour contrast). The view has FXAA off for both (FXAA would blur the LIC;
see docs/paraview-integration.md). Writes OUTDIR/colors.ok only if every check passes.
"""
import colorsys
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403

import psl_image_compare as pic
import psl_pv_scene

plugin, outdir = sys.argv[1], sys.argv[2]
root, ranks = psl_pv_scene.start(plugin, outdir)

GetSettingsProxy("RenderViewSettings").UseFXAA = 0
view = CreateView("RenderView")
sl, disp = psl_pv_scene.build_slice_scene(view)
# cell data beside the point data; an RGB array in [0, 1] for MapScalars off; NaN in part of RTData
cells = PointDatatoCellData(Input=sl)
cells.PassPointData = 1
rgb = Calculator(Input=cells, ResultArrayName="RGB", AttributeType="Point Data")
rgb.Function = "(coordsX+40)/80*iHat + (coordsY+40)/80*jHat + 0.6*kHat"
nan = PythonCalculator(Input=rgb, ArrayName="RTnan")
nan.Expression = "numpy.where(inputs[0].PointData['RTData'] > 200, numpy.nan, inputs[0].PointData['RTData'])"
Hide(sl, view)
disp = Show(nan, view)
disp.SelectInputVectors = ["POINTS", "V"]

# fixed lookup-table ranges: the same on every rank (a --symmetric run rescales each rank's
# table to its own piece otherwise) and on every run
RANGES = {"RTData": (60.0, 280.0), "V": (0.0, 60.0), "RTnan": (60.0, 200.0)}


def colour_by(assoc, name, comp=None, log=False, interpolate=1, single=False):
    disp.InterpolateScalarsBeforeMapping = interpolate
    disp.MapScalars = 1
    ColorBy(disp, (assoc, name) + ((comp,) if comp else ()))
    lut = GetColorTransferFunction(name)
    lut.AutomaticRescaleRangeMode = "Never"
    lo, hi = RANGES.get(name, (0.0, 1.0))
    if comp and comp != "Magnitude":
        lo, hi = -60.0, 60.0
    if log:
        lo = max(lo, 1.0)
    if single:
        lo = hi = 150.0  # a table with a single value
    lut.RescaleTransferFunction(lo, hi)
    lut.UseLogScale = 1 if log else 0
    lut.NanColor = [1.0, 1.0, 0.0]


def solid():
    ColorBy(disp, None)
    disp.DiffuseColor = [0.2, 0.6, 0.9]
    disp.AmbientColor = [0.2, 0.6, 0.9]


CONFIGS = [
    ("point scalars", lambda: colour_by("POINTS", "RTData")),
    ("cell scalars", lambda: colour_by("CELLS", "RTData")),
    ("vector magnitude", lambda: colour_by("POINTS", "V", "Magnitude")),
    ("vector component X", lambda: colour_by("POINTS", "V", "X")),
    ("interpolate scalars off", lambda: colour_by("POINTS", "RTData", interpolate=0)),
    ("log-scaled table", lambda: colour_by("POINTS", "RTData", log=True)),
    ("NaN values", lambda: colour_by("POINTS", "RTnan")),
    ("single-value table", lambda: colour_by("POINTS", "RTData", single=True)),
    ("direct RGB (MapScalars off)", None),
    ("solid colour", solid),
]


def render(rep, name, intensity):
    disp.Representation = rep
    if rep == "Parallel Surface LIC":
        disp.LICIntensity = intensity
    Render(view)
    path = os.path.join(outdir, "%s_%s_%d.png" % (name.replace(" ", "_").replace("(", "").replace(")", ""),
                                                 "lic" if rep != "Surface" else "surface",
                                                 int(10 * intensity)))
    SaveScreenshot(path, view, ImageResolution=psl_pv_scene.SIZE)
    return path


def hue_ok(ours, surface):
    """Hue of our pixels against the Surface pixels, where the Surface colour is clearly coloured."""
    s = surface.astype(float) / 255
    o = ours.astype(float) / 255
    chroma = s.max(axis=2) - s.min(axis=2)
    m = (chroma > 0.25) & (o.max(axis=2) - o.min(axis=2) > 0.02)
    if m.sum() < 100:
        return None, int(m.sum())
    hs = np.array([colorsys.rgb_to_hsv(*p)[0] for p in s[m][::7]])
    ho = np.array([colorsys.rgb_to_hsv(*p)[0] for p in o[m][::7]])
    d = np.abs(hs - ho)
    d = np.minimum(d, 1 - d) * 360
    return float((d <= 12).mean()), int(m.sum())


results = []
for name, setup in CONFIGS:
    if setup is None:
        ColorBy(disp, ("POINTS", "RGB"))
        disp.MapScalars = 0
    else:
        setup()
    # Ambient/Diffuse/Specular of the display: the mapper's own lighting on both
    disp.Ambient = 0.15 if name == "solid colour" else 0.0
    disp.Diffuse = 0.85 if name == "solid colour" else 1.0
    disp.Specular = 0.4 if name == "solid colour" else 0.0
    disp.SpecularPower = 20.0
    surface = render("Surface", name, 0)
    plain = render("Parallel Surface LIC", name, 0.0)
    lic = render("Parallel Surface LIC", name, 0.8)
    results.append((name, surface, plain, lic))

# EnhanceContrast with the built-in's modes: Color Only / LIC and Color stretch the HSL
# lightness of the final colour to the full range (its robust range over all ranks)
colour_by("POINTS", "RTData")
disp.Representation = "Parallel Surface LIC"
disp.LICIntensity = 0.8
contrast_images = {}
for mode in ("LIC Only", "Color Only", "LIC and Color"):
    disp.PSLEnhanceContrast = mode
    Render(view)
    path = os.path.join(outdir, "contrast_%s.png" % mode.replace(" ", "_"))
    SaveScreenshot(path, view, ImageResolution=psl_pv_scene.SIZE)
    contrast_images[mode] = path
disp.PSLEnhanceContrast = "LIC Only"

if root:
    failures = []
    # covered pixels: those of the LIC Only image (a lightness stretched to 0 is black)
    cov = pic.read_png(contrast_images["LIC Only"]).max(axis=2) > 0
    for mode, path in contrast_images.items():
        img = pic.read_png(path).astype(float) / 255
        light = 0.5 * (img.max(axis=2) + img.min(axis=2))[cov]
        lo, hi = np.quantile(light, [0.005, 0.995])
        least, greatest = float(light.min()), float(light.max())
        want = mode != "LIC Only"
        # the colour stretch maps the least lightness to 0 and the greatest to 1, as the
        # built-in's; without it the 0.5%..99.5% range stays inside
        ok = (least <= 0.02 and greatest >= 0.98) if want else (lo > 0.03 or hi < 0.97)
        print("EnhanceContrast %-14s lightness %.3f .. %.3f (0.5%%..99.5%% quantiles %.3f .. %.3f)"
              " %s" % (mode, least, greatest, lo, hi, "PASS" if ok else "FAIL"))
        if not ok:
            failures.append("EnhanceContrast %s: lightness range %.3f .. %.3f" % (mode, lo, hi))
    for name, surface, plain, lic in results:
        a, b = pic.read_png(surface), pic.read_png(plain)
        covered = (a.max(axis=2) > 0) | (b.max(axis=2) > 0)
        d = np.abs(a - b).max(axis=2)[covered]
        within2 = float((d <= 2).mean()) if d.size else 0.0
        ok = d.size > 1000 and within2 >= 0.99
        img = pic.read_png(lic)
        frac, n = hue_ok(img, a)
        hue = frac is None or frac >= 0.95
        contrast = pic.neighbour_contrast(img)
        if contrast < 4:
            failures.append("%s: no LIC streaks with LICIntensity 0.8 (neighbour contrast %.1f)"
                            % (name, contrast))
        print("%-28s LICIntensity 0 vs Surface: %.4f within 2/255 (mean %.3f, max %d, %d px) %s;"
              " LIC on, hue kept: %s (%d px) %s" % (
                  name, within2, float(d.mean()) if d.size else -1, int(d.max()) if d.size else -1,
                  d.size, "PASS" if ok else "FAIL",
                  "n/a" if frac is None else "%.3f" % frac, n, "PASS" if hue else "FAIL"))
        if not ok:
            failures.append("%s: differs from the Surface representation" % name)
        if not hue:
            failures.append("%s: the LIC changes the colour map's hue" % name)
    pic.write_verdict(os.path.join(outdir, "colors.ok"), failures, " (%d rank(s))" % ranks)
