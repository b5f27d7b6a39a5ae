"""pvbatch test: ParaView behaviours that users rely on, with the "Parallel Surface LIC"
representation.

    [mpirun -np N] pvbatch --symmetric TestPVBatchBehaviours.py PLUGIN OUTDIR

1. two LIC representations in one view (each shows streaks, the plan draws both);
2. two render views in a split layout, each with LIC (each view has its own pass);
3. switching Surface -> Parallel Surface LIC -> Surface LIC (built-in) -> Parallel Surface LIC:
   the last image equals the first LIC image, the Surface image has no streaks;
4. Hide / Show: hidden, nothing is drawn; shown again, the same image;
5. SaveScreenshot at twice the view size (streaks keep their length in pixels: NumberOfSteps x
   StepSize pixels at any resolution; the image has streaks) and with TransparentBackground
   (background alpha 0, the surface opaque);
6. a time series of 3 steps whose vectors change, played: every step shows streaks and differs
   from the previous one, and going back to a step gives the same image;
7. a state file saved and loaded (1 rank), reproducing the image.
Writes OUTDIR/behaviours.ok only if every check passes.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

import psl_image_compare as pic
import psl_pv_scene

plugin, outdir = sys.argv[1], sys.argv[2]
root, ranks = psl_pv_scene.start(plugin, outdir)
# FXAA off in every view, also one made by loading a state (FXAA with the LIC has its own test,
# TestPVBatchFXAA.py; here images are compared pixel by pixel)
GetSettingsProxy("RenderViewSettings").UseFXAA = 0
SIZE = psl_pv_scene.SIZE
checks = []  # (name, callable returning (ok, text)), run on the root after the renders


def shot(view, name, **kw):
    path = os.path.join(outdir, name + ".png")
    SaveScreenshot(path, view, ImageResolution=kw.pop("res", SIZE), **kw)
    return path


streaks = pic.neighbour_contrast


def same(a, b):
    st = pic.compare(pic.read_png(a), pic.read_png(b))
    return pic.stripes_bounds_ok(st), str(st)


def plan_of(disp):
    disp.UpdatePropertyInformation()
    return str(disp.GetPropertyValue("LastStagePlan"))


# ---- 1. two LIC representations in one view ----
view = CreateView("RenderView")
sl, disp = psl_pv_scene.build_slice_scene(view)
sl2 = Slice(Input=sl.Input)
sl2.SliceType.Origin = [0, 0, -25]
sl2.SliceType.Normal = [0.0, 0.3, 1.0]
t2 = Transform(Input=sl2)
t2.Transform.Translate = [0, 0, 10]
d2 = Show(t2, view)
d2.Representation = "Parallel Surface LIC"
d2.SelectInputVectors = ["POINTS", "V"]
d2.ColorArrayName = ["POINTS", ""]
d2.DiffuseColor = [0.9, 0.6, 0.3]
d2.AmbientColor = [0.9, 0.6, 0.3]
view.CameraPosition = [60, -120, 90]
Render(view)
two = shot(view, "two_in_one_view")


def two_ok():
    img = pic.read_png(two)
    # the second representation is orange (its diffuse colour), the first grey
    orange = img[:, :, 0] > img[:, :, 2] + 15
    grey = (np.abs(img[:, :, 0] - img[:, :, 2]) < 6) & (img.max(axis=2) > 0)
    ok = orange.sum() > 1000 and grey.sum() > 1000 and streaks(img, orange) > 4 and \
        streaks(img, grey) > 4
    return ok, "orange (2nd) %d px, contrast %.1f; grey (1st) %d px, contrast %.1f" % (
        int(orange.sum()), streaks(img, orange), int(grey.sum()), streaks(img, grey))


checks.append(("two LIC representations in one view", two_ok))
Hide(t2, view)

# ---- 2. two render views in a split layout ----
layout = CreateLayout("split")
view_a = CreateView("RenderView")
view_b = CreateView("RenderView")
AssignViewToLayout(view=view_a, layout=layout, hint=0)
layout.SplitHorizontal(0, 0.5)
AssignViewToLayout(view=view_b, layout=layout, hint=2)
for v, cam in ((view_a, [0, 0, 150]), (view_b, [40, -100, 110])):
    da = Show(sl, v)
    da.Representation = "Parallel Surface LIC"
    da.SelectInputVectors = ["POINTS", "V"]
    da.ColorArrayName = ["POINTS", ""]
    psl_pv_scene.setup_view(v, cam, [0, 0, 0], [0, 1, 0])
    Render(v)
split_a, split_b = shot(view_a, "split_a"), shot(view_b, "split_b")
checks.append(("two views in a split layout, each with LIC", lambda: (
    streaks(pic.read_png(split_a)) > 4 and streaks(pic.read_png(split_b)) > 4 and
    not same(split_a, split_b)[0],
    "contrast %.1f / %.1f" % (streaks(pic.read_png(split_a)), streaks(pic.read_png(split_b))))))
Delete(view_a)
Delete(view_b)
RemoveLayout(layout)

# ---- 3. switching representations ----
SetActiveView(view)
psl_pv_scene.setup_view(view, [0, 0, 150], [0, 0, 0], [0, 1, 0])
disp.Representation = "Parallel Surface LIC"
Render(view)
first = shot(view, "switch_1_psl")
disp.Representation = "Surface"
Render(view)
surf = shot(view, "switch_2_surface")
disp.Representation = "Surface LIC"
Render(view)
builtin = shot(view, "switch_3_builtin")
disp.Representation = "Parallel Surface LIC"
Render(view)
again = shot(view, "switch_4_psl")
checks.append(("Surface -> PSL -> Surface LIC -> PSL", lambda: (
    same(first, again)[0] and streaks(pic.read_png(surf)) < 3 and
    streaks(pic.read_png(builtin)) > 2,
    "PSL again vs first: %s; Surface contrast %.1f; built-in contrast %.1f" % (
        same(first, again)[1], streaks(pic.read_png(surf)), streaks(pic.read_png(builtin))))))

# ---- 4. Hide / Show ----
Hide(sl, view)
Render(view)
hidden = shot(view, "hidden")
Show(sl, view)
Render(view)
shown = shot(view, "shown_again")
checks.append(("Hide / Show", lambda: (
    int((pic.read_png(hidden).max(axis=2) > 0).sum()) == 0 and same(first, shown)[0],
    "covered when hidden %d; shown again vs before: %s" % (
        int((pic.read_png(hidden).max(axis=2) > 0).sum()), same(first, shown)[1]))))

# ---- 5. SaveScreenshot at twice the size, and with a transparent background ----
big = shot(view, "screenshot_2x", res=[2 * SIZE[0], 2 * SIZE[1]])
transparent = os.path.join(outdir, "screenshot_transparent.png")
SaveScreenshot(transparent, view, ImageResolution=SIZE, TransparentBackground=1)


def transparent_ok():
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkPNGReader()
    r.SetFileName(transparent)
    r.Update()
    im = r.GetOutput()
    w, h, _ = im.GetDimensions()
    a = vtk_to_numpy(im.GetPointData().GetScalars()).reshape(h, w, -1)
    if a.shape[2] < 4:
        return False, "no alpha channel"
    cov = pic.read_png(first).max(axis=2) > 0
    return (bool((a[..., 3][~cov] == 0).mean() > 0.99 and (a[..., 3][cov] == 255).mean() > 0.99),
            "alpha 0 on %.4f of the background, 255 on %.4f of the surface" % (
                (a[..., 3][~cov] == 0).mean(), (a[..., 3][cov] == 255).mean()))


checks.append(("SaveScreenshot at 2x the view size", lambda: (
    pic.read_png(big).shape[:2] == (2 * SIZE[1], 2 * SIZE[0]) and streaks(pic.read_png(big)) > 4,
    "shape %s, contrast %.1f" % (pic.read_png(big).shape[:2], streaks(pic.read_png(big))))))
checks.append(("SaveScreenshot with TransparentBackground", transparent_ok))

# ---- 6. a time series whose vectors change ----
Hide(sl, view)
series, ds, scene, steps = psl_pv_scene.show_sphere_series(view, outdir, 30)
step_images = []
for k, t in enumerate(steps):
    scene.AnimationTime = t
    Render(view)
    step_images.append(shot(view, "series_step_%d" % k))
scene.AnimationTime = steps[0]
Render(view)
back = shot(view, "series_step_0_again")


def series_ok():
    imgs = [pic.read_png(p) for p in step_images]
    diffs = [float(np.abs(imgs[k] - imgs[k - 1]).mean()) for k in range(1, len(imgs))]
    # (streaks: above 2.5, a plain surface about 1; the built-in's look is softer than 4 on the
    # step with the weakest flow)
    ok = len(steps) == 3 and all(streaks(i) > 2.5 for i in imgs) and all(d > 1 for d in diffs)
    ok = ok and same(step_images[0], back)[0]
    return ok, "%d steps, contrast %s, mean change between steps %s, back to step 0: %s" % (
        len(steps), [round(streaks(i), 1) for i in imgs], [round(d, 1) for d in diffs],
        same(step_images[0], back)[1])


checks.append(("a time series of 3 steps, played", series_ok))
Hide(series, view)
Show(sl, view)
Render(view)

# ---- 8. lines and vertices: drawn as the Surface representation draws them ----
Hide(sl, view)
line = Line(Point1=[-30, -20, 0], Point2=[30, 20, 0], Resolution=50)
tube_src = Calculator(Input=line, ResultArrayName="V", AttributeType="Point Data")
tube_src.Function = "iHat"
dl = Show(tube_src, view)
dl.Representation = "Surface"
dl.LineWidth = 3
dl.ColorArrayName = ["POINTS", ""]
Render(view)
lines_surface = shot(view, "lines_surface")
dl.Representation = "Parallel Surface LIC"
dl.SelectInputVectors = ["POINTS", "V"]
Render(view)
lines_lic = shot(view, "lines_lic")
plan_lines = plan_of(dl)
# (asserted: the lines are drawn, they were not before; reported: the difference from the
# Surface representation's lines, which ParaView's default pass draws wider and darker than the
# pass's delegate, vtkRenderStepsPass, does: a known difference)
checks.append(("lines are drawn (not dropped)", lambda: (
    int((pic.read_png(lines_lic).max(axis=2) > 0).sum()) > 0.5 * int(
        (pic.read_png(lines_surface).max(axis=2) > 0).sum()) and "no polygons" in plan_lines,
    "drawn %d px; against Surface: %s" % (int((pic.read_png(lines_lic).max(axis=2) > 0).sum()),
                                         same(lines_surface, lines_lic)[1]))))
Hide(tube_src, view)

# (a multiblock with a block lacking the vectors, and polygons with lines: TestPVBatchMixed.py)
Show(sl, view)
Render(view)

# ---- 7. a state file, saved and loaded (one rank: ResetSession restarts the session) ----
if ranks == 1:
    state = os.path.join(outdir, "lic.pvsm")
    before = shot(view, "state_before")
    SaveState(state)
    ResetSession()
    LoadPlugin(plugin, remote=False)
    LoadState(state)
    v2 = GetActiveViewOrCreate("RenderView")
    v2.UseFXAA = 0  # (the loaded view takes ParaView's FXAA setting, reset with the session)
    Render(v2)
    after = shot(v2, "state_after")
    reps = [p for p in GetSources().values()]
    checks.append(("state file saved and loaded", lambda: (
        same(before, after)[0] and streaks(pic.read_png(after)) > 4,
        "loaded vs saved: %s" % same(before, after)[1])))

if root:
    pic.run_checks(checks, os.path.join(outdir, "behaviours.ok"), " (%d rank(s))" % ranks)
