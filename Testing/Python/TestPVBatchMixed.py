"""pvbatch test: data that is not only polygons with the vectors (ParaView fidelity, items 7, 8).

    [mpirun -np N] pvbatch --symmetric TestPVBatchMixed.py PLUGIN OUTDIR

1. a multiblock of the Wavelet slice (with the vectors "V") and a sphere beside it (without):
   LIC on the slice, the sphere exactly as the Surface representation draws it (within 2/255 on
   99% of its pixels), the warning names the sphere's block;
2. the same multiblock coloured by RTData, which only the slice has: with LICIntensity 0 the image
   equals the Surface representation's (within 2/255 on 99% of covered pixels; the sphere gets the
   mapper's colour for a missing array, as in the Surface representation);
3. one polydata of polygons and lines (Append Geometry of the slice and a polyline, both with
   "V"): the lines are drawn (they were dropped before) and the polygons show streaks; with
   LICIntensity 0 the whole image equals the Surface representation's within 2/255 on 99% of
   covered pixels;
4. a Calculator that makes the vectors only where its input array exists (rank 0's piece): LIC
   there, the Surface representation's image elsewhere, and no hang;
5. a translucent sphere (Opacity 0.5) in front of the LIC slice stays visible: the LIC surface is
   drawn before translucent geometry and overlays, not over them; with LICIntensity 0 the
   sphere's pixels equal the Surface representation's within 2/255 on 99% (1 and N ranks).
Writes OUTDIR/mixed.ok only if every check passes.
"""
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
Hide(sl, view)
psl_pv_scene.setup_view(view, [0, 0, 190], [10, 0, 0], [0, 1, 0])
checks = []


def shot(name):
    return pic.read_png(psl_pv_scene.screenshot(view, outdir, name))


def plan_and_warning(d):
    d.UpdatePropertyInformation()
    return str(d.GetPropertyValue("LastStagePlan")), str(d.GetPropertyValue("LastWarning"))


def within2(a, b, mask=None):
    return pic.within(a, b, 2, mask)


# ---- 1. and 2. a multiblock with a block lacking the vectors ----
sphere = Sphere(Center=[55, 0, 0], Radius=12, ThetaResolution=48, PhiResolution=48)
group = GroupDatasets(Input=[sl, sphere])
dg = Show(group, view)
dg.ColorArrayName = ["POINTS", ""]
dg.DiffuseColor = [0.9, 0.7, 0.4]
dg.AmbientColor = [0.9, 0.7, 0.4]
dg.Representation = "Surface"
g_surface = shot("group_surface")
dg.Representation = "Parallel Surface LIC"
dg.SelectInputVectors = ["POINTS", "V"]
g_lic = shot("group_lic")
g_plan, g_warn = plan_and_warning(dg)
# where the sphere is: its pixels drawn alone
Hide(group, view)
ds = Show(sphere, view)
ds.Representation = "Surface"
sphere_mask = shot("sphere_alone").max(axis=2) > 0
Hide(sphere, view)
Show(group, view)
slice_mask = (g_surface.max(axis=2) > 0) & ~sphere_mask
checks.append(("multiblock: the block lacking the vectors drawn as Surface", lambda: (
    within2(g_surface, g_lic, sphere_mask) >= 0.99 and sphere_mask.sum() > 1000,
    "%.4f within 2/255 on %d sphere px" % (within2(g_surface, g_lic, sphere_mask),
                                           int(sphere_mask.sum())))))
checks.append(("multiblock: LIC on the block with the vectors", lambda: (
    pic.neighbour_contrast(g_lic, slice_mask) > 4,
    "neighbour contrast %.1f on the slice (Surface: %.1f)" % (
        pic.neighbour_contrast(g_lic, slice_mask), pic.neighbour_contrast(g_surface, slice_mask)))))
checks.append(("multiblock: the warning names the block", lambda: (
    "blocks 2 of 2" in g_warn or (ranks > 1 and "blocks" in g_warn),
    [l for l in g_warn.split("\n") if l][:3])))
# (the plan is the root's: on several ranks the root may hold only the sphere, whose whole prop
# then lacks the vectors)
checks.append(("multiblock: the plan says what was drawn without LIC", lambda: (
    "remainder drawn without LIC" in g_plan or (ranks > 1 and "no point array 'V'" in g_plan),
    [l for l in g_plan.split("\n") if "remainder" in l or "skipped" in l])))

ColorBy(dg, ("POINTS", "RTData"))
lut = GetColorTransferFunction("RTData")
lut.AutomaticRescaleRangeMode = "Never"
lut.RescaleTransferFunction(40.0, 280.0)
dg.Representation = "Surface"
c_surface = shot("group_rtdata_surface")
dg.Representation = "Parallel Surface LIC"
dg.LICIntensity = 0.0
c_plain = shot("group_rtdata_plain")
dg.LICIntensity = 0.8
c_lic = shot("group_rtdata_lic")
checks.append(("colour by an array on some blocks, LICIntensity 0 = Surface", lambda: (
    within2(c_surface, c_plain) >= 0.99, "%.4f within 2/255 (%s)" % (
        within2(c_surface, c_plain), pic.compare(c_surface, c_plain)))))
checks.append(("colour by an array on some blocks, LIC on: streaks on the slice", lambda: (
    pic.neighbour_contrast(c_lic, slice_mask) > 4,
    "neighbour contrast %.1f" % pic.neighbour_contrast(c_lic, slice_mask))))
Hide(group, view)

# ---- 3. polygons and lines in one polydata ----
line = PolyLineSource(Points=[-50, -30, 5, -20, 25, 5, 20, -25, 5, 50, 30, 5])
line_v = Calculator(Input=line, ResultArrayName="V", AttributeType="Point Data")
line_v.Function = "iHat"
mixed = AppendGeometry(Input=[sl, line_v])
dm = Show(mixed, view)
dm.ColorArrayName = ["POINTS", ""]
dm.LineWidth = 1
dm.Representation = "Surface"
m_surface = shot("mixed_surface")
dm.Representation = "Parallel Surface LIC"
dm.SelectInputVectors = ["POINTS", "V"]
dm.LICIntensity = 0.0
m_plain = shot("mixed_plain")
dm.LICIntensity = 0.8
m_lic = shot("mixed_lic")
Hide(mixed, view)
dl = Show(line_v, view)
dl.ColorArrayName = ["POINTS", ""]
dl.DiffuseColor = [1, 1, 1]
dl.AmbientColor = [1, 1, 1]
line_mask = shot("line_alone").max(axis=2) > 0
Hide(line_v, view)
checks.append(("polygons and lines: the lines are drawn", lambda: (
    within2(m_surface, m_plain, line_mask) >= 0.9 and line_mask.sum() > 100,
    "%.4f of %d line px within 2/255 of Surface" % (within2(m_surface, m_plain, line_mask),
                                                    int(line_mask.sum())))))
checks.append(("polygons and lines, LICIntensity 0 = Surface", lambda: (
    within2(m_surface, m_plain) >= 0.99, "%.4f within 2/255" % within2(m_surface, m_plain))))
checks.append(("polygons and lines: streaks on the polygons", lambda: (
    pic.neighbour_contrast(m_lic, ~line_mask) > 4,
    "neighbour contrast %.1f" % pic.neighbour_contrast(m_lic, ~line_mask))))

# ---- 5. a translucent prop in front of the LIC surface (drawn after it, not overwritten) ----
Show(sl, view)
disp.ColorArrayName = ["POINTS", ""]
ball = Sphere(Center=[0, 0, 20], Radius=15, ThetaResolution=32, PhiResolution=32)
db = Show(ball, view)
db.Opacity = 0.5
db.DiffuseColor = [1.0, 0.2, 0.2]
db.AmbientColor = [1.0, 0.2, 0.2]
disp.Representation = "Surface"
t_surface = shot("translucent_surface")
disp.Representation = "Parallel Surface LIC"
t_lic = shot("translucent_lic")
disp.LICIntensity = 0.0
t_plain = shot("translucent_plain")
disp.LICIntensity = 0.8
Hide(ball, view)
Hide(sl, view)


def translucent_ok():
    red = (t_surface[:, :, 0] > t_surface[:, :, 2] + 40)  # the sphere over the slice
    frac = float((t_lic[:, :, 0] > t_lic[:, :, 2] + 40)[red].mean()) if red.any() else 0.0
    # the sphere blended over the LIC surface as over the Surface representation's slice: with
    # LICIntensity 0 the same pixels (on several ranks too: every rank holds the LIC surfaces
    # under its own translucent pieces); with the LIC, red over the streaks (dark streaks under
    # the half-transparent red fail the "red" test on some pixels: reported)
    w2 = within2(t_surface, t_plain, red)
    ok = w2 >= 0.99 and red.sum() > 2000 and frac > 0.75
    return ok, "LICIntensity 0: %.4f of %d sphere px within 2/255; with LIC %.4f of them red" % (
        w2, int(red.sum()), frac)


checks.append(("a translucent prop in front stays visible", translucent_ok))

# ---- 4. a Calculator whose input array exists on rank 0's piece only ----
spread = RedistributeDataSet(Input=sl)
prog = ProgrammableFilter(Input=spread)
prog.Script = """
from vtkmodules.vtkParallelCore import vtkMultiProcessController
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
if vtkMultiProcessController.GetGlobalController().GetLocalProcessId() != 0:
    out.GetPointData().RemoveArray("V")
"""
calc = Calculator(Input=prog, ResultArrayName="W", AttributeType="Point Data")
calc.Function = "V"
calc.ResultArrayType = "Float"
dc = Show(calc, view)
dc.ColorArrayName = ["POINTS", ""]
dc.Representation = "Surface"
k_surface = shot("calc_surface")
dc.Representation = "Parallel Surface LIC"
dc.SelectInputVectors = ["POINTS", "W"]
k_lic = shot("calc_lic")
k_plan, k_warn = plan_and_warning(dc)


def calc_ok():
    cov = (k_surface.max(axis=2) > 0) & (k_lic.max(axis=2) > 0)
    d = np.abs(k_surface - k_lic).max(axis=2)
    plain, lic = int((cov & (d <= 2)).sum()), int((cov & (d > 2)).sum())
    n = int(cov.sum())
    ok = lic > 0.1 * n and (ranks == 1 or plain > 0.1 * n)
    return ok, "%d px with LIC, %d px as Surface of %d; warning: %s" % (
        lic, plain, n, [l for l in k_warn.split("\n") if l][:2])


checks.append(("Calculator vectors on some ranks", calc_ok))

if root:
    pic.run_checks(checks, os.path.join(outdir, "mixed.ok"), " (%d rank(s))" % ranks)
