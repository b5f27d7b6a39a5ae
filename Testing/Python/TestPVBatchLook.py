"""pvbatch test and measurement: at the built-in Surface LIC's settings ours looks like it.

    pvbatch TestPVBatchLook.py PLUGIN OUTDIR FOAM_CASE

Three scenes coloured by a scalar, 400x400, FXAA off: the tests' slice of a Wavelet (RTData), a
sphere (a height field) and a slice of OpenFOAM's 3D lid-driven cavity (the pressure). Each is
rendered as "Surface", as the built-in "Surface LIC" and as ours with the same property values
(the shared names set both; the defaults otherwise), in ColorMode Blend and Multiply, with
EnhanceContrast Off and Color Only. Per image, over the pixels the Surface image covers: the
CIELAB lightness mean and standard deviation, and the mean HSV saturation relative to the
Surface image's. Checks, per case: ours within 15% of the built-in's lightness mean and
deviation, and its relative saturation within 0.1 of the built-in's. One case, KNOWN_GAPS, is
outside with the default noise and only reported: the built-in's stored noise texture gives its
LIC a longer bright tail, which widens its min-max colour stretch; that case is checked again
with GenerateNoiseTexture on (the same noise for both). Also measured and written:
ours with RobustContrast (the crisper look, not checked), and the effect of MinNoiseValue 0.4 /
MaxNoiseValue 0.6 with GenerateNoiseTexture on (ours must change in the built-in's direction,
by an effect within 2x of the built-in's). Writes OUTDIR/look.json, OUTDIR/look.png (side by
side) and, if every check passes, OUTDIR/look.ok.
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403

import psl_image_compare as pic
import psl_pv_scene

plugin, outdir, case = sys.argv[1], sys.argv[2], sys.argv[3]
root, ranks = psl_pv_scene.start(plugin, outdir)
GetSettingsProxy("RenderViewSettings").UseFXAA = 0


def slice_scene(view):
    sl, disp = psl_pv_scene.build_slice_scene(view, "Surface")
    ColorBy(disp, ("POINTS", "RTData"))
    return disp, "RTData", (60.0, 280.0)


def sphere_scene(view):
    return psl_pv_scene.build_sphere_scene(view), "height", (-1.2, 1.2)


def foam_scene(view):
    reader = OpenFOAMReader(FileName=case)
    reader.MeshRegions = ["internalMesh"]
    reader.CellArrays = ["U", "p"]
    reader.UpdatePipelineInformation()
    GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
    GetAnimationScene().AnimationTime = reader.TimestepValues[-1]
    sl = Slice(Input=MergeBlocks(Input=reader))
    sl.SliceType.Origin = [0.05, 0.05, 0.05]
    sl.SliceType.Normal = [0.15, 0.1, 1.0]
    disp = Show(sl, view)
    disp.SelectInputVectors = ["POINTS", "U"]
    psl_pv_scene.setup_view(view, [0.05, 0.05, 0.24], [0.05, 0.05, 0.05], [0, 1, 0])
    ColorBy(disp, ("POINTS", "p"))
    return disp, "p", (-0.3, 0.3)


def set_mode(disp, rep, color_mode, contrast):
    disp.Representation = rep
    if rep == "Surface":
        return
    prefix = "PSL" if rep == "Parallel Surface LIC" else ""
    disp.SetPropertyWithName(prefix + "ColorMode", color_mode)
    disp.SetPropertyWithName(prefix + "EnhanceContrast", contrast)


def stats(img, cov, surface_sat):
    L = pic.lab_image(img)[..., 0][cov]
    sat = float(pic.hsv_saturation(img)[cov].mean())
    return {"L_mean": float(L.mean()), "L_sd": float(L.std()),
            "saturation": sat / surface_sat if surface_sat > 0 else 0.0}


# the one case measured outside the bounds (docs/drop-in.md): reported, not asserted
KNOWN_GAPS = {"sphere_Multiply_ColorOnly"}
results, table, figure, noises = [], {}, [], {}
for scene_name, build in (("slice", slice_scene), ("sphere", sphere_scene), ("foam", foam_scene)):
    view = CreateView("RenderView")
    disp, array, rng = build(view)
    lut = GetColorTransferFunction(array)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(*rng)
    disp.Representation = "Surface"
    surface = psl_pv_scene.screenshot(view, outdir, scene_name + "_surface")
    for color_mode in ("Blend", "Multiply"):
        for contrast in ("Off", "Color Only"):
            tag = "%s_%s_%s" % (scene_name, color_mode, contrast.replace(" ", ""))
            paths = {}
            for who, rep in (("builtin", "Surface LIC"), ("ours", "Parallel Surface LIC")):
                set_mode(disp, rep, color_mode, contrast)
                paths[who] = psl_pv_scene.screenshot(view, outdir, tag + "_" + who)
            disp.RobustContrast = 1
            paths["crisp"] = psl_pv_scene.screenshot(view, outdir, tag + "_crisp")
            disp.RobustContrast = 0
            if tag in KNOWN_GAPS:
                # the same noise for both (the generated one): the gap is the built-in's stored
                # default noise texture, whose LIC has a longer bright tail (docs/drop-in.md)
                disp.GenerateNoiseTexture = 1
                for who, rep in (("builtin_gen", "Surface LIC"), ("ours_gen", "Parallel Surface LIC")):
                    set_mode(disp, rep, color_mode, contrast)
                    paths[who] = psl_pv_scene.screenshot(view, outdir, tag + "_" + who)
                disp.GenerateNoiseTexture = 0
            table[tag] = paths
            if scene_name == "sphere" and contrast == "Off":
                figure.append((tag, surface, paths))
    # the noise's value range: the built-in's effect and ours (GenerateNoiseTexture on)
    noise = {}
    for who, rep in (("builtin", "Surface LIC"), ("ours", "Parallel Surface LIC")):
        set_mode(disp, rep, "Blend", "Off")
        disp.GenerateNoiseTexture = 1
        disp.MinNoiseValue, disp.MaxNoiseValue = 0.0, 0.8
        a = psl_pv_scene.screenshot(view, outdir, scene_name + "_noise_full_" + who)
        disp.MinNoiseValue, disp.MaxNoiseValue = 0.4, 0.6
        b = psl_pv_scene.screenshot(view, outdir, scene_name + "_noise_narrow_" + who)
        disp.MinNoiseValue, disp.MaxNoiseValue = 0.0, 0.8
        disp.GenerateNoiseTexture = 0
        noise[who] = (a, b)
    noises[scene_name] = noise
    table[scene_name + "_surface"] = surface
    Delete(disp)
    Delete(view)

if root:
    measured = {}
    for scene_name in ("slice", "sphere", "foam"):
        surface = pic.read_png(table[scene_name + "_surface"])
        cov = surface.max(axis=2) > 0
        ssat = float(pic.hsv_saturation(surface)[cov].mean())
        for tag, paths in table.items():
            if not tag.startswith(scene_name + "_") or not isinstance(paths, dict) or \
                    "builtin" not in paths:
                continue
            m = {who: stats(pic.read_png(p), cov, ssat) for who, p in paths.items()}
            measured[tag] = m
            b, o = m["builtin"], m["ours"]
            ok = (abs(o["L_mean"] - b["L_mean"]) <= 0.15 * b["L_mean"] and
                  abs(o["L_sd"] - b["L_sd"]) <= 0.15 * b["L_sd"] and
                  abs(o["saturation"] - b["saturation"]) <= 0.1)
            known = tag in KNOWN_GAPS
            results.append(("%s: ours like the built-in%s" % (
                tag, " (known gap, reported)" if known else ""), ok or known,
                            "L* mean %.1f / %.1f, sd %.1f / %.1f, saturation %.2f / %.2f "
                            "(ours / built-in; crisp: %.1f, %.1f, %.2f)" % (
                                o["L_mean"], b["L_mean"], o["L_sd"], b["L_sd"], o["saturation"],
                                b["saturation"], m["crisp"]["L_mean"], m["crisp"]["L_sd"],
                                m["crisp"]["saturation"])))
            if known:
                b, o = m["builtin_gen"], m["ours_gen"]
                ok = (abs(o["L_mean"] - b["L_mean"]) <= 0.15 * b["L_mean"] and
                      abs(o["L_sd"] - b["L_sd"]) <= 0.15 * b["L_sd"] and
                      abs(o["saturation"] - b["saturation"]) <= 0.1)
                results.append(("%s, both with GenerateNoiseTexture: ours like the built-in" % tag,
                                ok, "L* mean %.1f / %.1f, sd %.1f / %.1f, saturation %.2f / %.2f" % (
                                    o["L_mean"], b["L_mean"], o["L_sd"], b["L_sd"],
                                    o["saturation"], b["saturation"])))
        noise = noises[scene_name]
        effect = {}
        for who, (a, b) in noise.items():
            x, y = pic.read_png(a), pic.read_png(b)
            effect[who] = float(pic.lab_image(y)[..., 0][cov].mean() -
                                pic.lab_image(x)[..., 0][cov].mean())
        measured[scene_name + "_noise"] = effect
        eb, eo = effect["builtin"], effect["ours"]
        ok = eb * eo > 0 and 0.5 * abs(eb) <= abs(eo) <= 2 * abs(eb)
        results.append(("%s: Min/MaxNoiseValue 0.4/0.6 change ours as the built-in's" % scene_name,
                        ok, "L* mean change %.2f (ours) / %.2f (built-in)" % (eo, eb)))
    with open(os.path.join(outdir, "look.json"), "w") as f:
        json.dump(measured, f, indent=1)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(len(figure), 4, figsize=(12, 3.2 * len(figure)))
        for row, (tag, surface, paths) in zip(axes, figure):
            for ax, (title, p) in zip(row, (("Surface", surface), ("built-in", paths["builtin"]),
                                            ("ours", paths["ours"]),
                                            ("ours, RobustContrast", paths["crisp"]))):
                ax.imshow(pic.read_png(p)[::-1].astype(np.uint8))
                ax.set_title("%s: %s" % (tag, title), fontsize=8)
                ax.axis("off")
        fig.tight_layout()
        fig.savefig(os.path.join(outdir, "look.png"), dpi=80)
    except ImportError:
        print("(matplotlib missing: no figure)")
    pic.report_results(results, os.path.join(outdir, "look.ok"), " (%d rank(s))" % ranks)
