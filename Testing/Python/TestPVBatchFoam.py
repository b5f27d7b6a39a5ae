"""pvbatch test: a real simulation result through one of ParaView's own readers.

    [mpirun -np N] pvbatch --symmetric TestPVBatchFoam.py PLUGIN OUTDIR CASE.foam [REFERENCE.png]

OpenFOAM's lid-driven cavity, 3D (Data/OpenFOAM/cavity3d, read by ParaView's OpenFOAM reader,
spread over the ranks by Redistribute DataSet), a slice through the cube's middle coloured by the
pressure p, the LIC of the velocity U (the reader's cell-to-point data):
1. LICIntensity 0 equals the Surface representation (within 2/255 on 99% of covered pixels);
2. with the LIC on: streaks on the slice, the colours' hue kept under them;
3. with REFERENCE (a separate 1-rank run's LIC image), the stripes bounds against it.
Writes OUTDIR/foam.ok only if every check passes.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403

import psl_image_compare as pic
import psl_pv_scene

plugin, outdir, case = sys.argv[1], sys.argv[2], sys.argv[3]
reference = sys.argv[4] if len(sys.argv) > 4 else None
root, ranks = psl_pv_scene.start(plugin, outdir)
GetSettingsProxy("RenderViewSettings").UseFXAA = 0
view = CreateView("RenderView")
reader = OpenFOAMReader(FileName=case)
reader.MeshRegions = ["internalMesh"]
reader.CellArrays = ["U", "p"]
reader.UpdatePipelineInformation()
times = reader.TimestepValues
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
scene.AnimationTime = times[-1]
spread = RedistributeDataSet(Input=MergeBlocks(Input=reader))
sl = Slice(Input=spread)
sl.SliceType.Origin = [0.05, 0.05, 0.05]
sl.SliceType.Normal = [0.15, 0.1, 1.0]
d = Show(sl, view)
psl_pv_scene.setup_view(view, [0.05, 0.05, 0.24], [0.05, 0.05, 0.05], [0, 1, 0])
ColorBy(d, ("POINTS", "p"))
lut = GetColorTransferFunction("p")
lut.AutomaticRescaleRangeMode = "Never"
lut.RescaleTransferFunction(-0.3, 0.3)


def shot(name):
    return psl_pv_scene.screenshot(view, outdir, name)


d.Representation = "Surface"
surface = shot("foam_surface")
d.Representation = "Parallel Surface LIC"
d.SelectInputVectors = ["POINTS", "U"]
d.LICIntensity = 0.0
plain = shot("foam_plain")
d.LICIntensity = 0.8
lic = shot("foam_lic")
d.UpdatePropertyInformation()
warning = str(d.GetPropertyValue("LastWarning"))

if root:
    failures = []
    a, b, c = pic.read_png(surface), pic.read_png(plain), pic.read_png(lic)
    cov = (a.max(axis=2) > 0) | (b.max(axis=2) > 0)
    within2 = pic.within(a, b, 2)
    print("OpenFOAM cavity (time %g, %d covered px): LICIntensity 0 vs Surface %.4f within 2/255" %
          (times[-1], int(cov.sum()), within2))
    if cov.sum() < 50000 or within2 < 0.99:
        failures.append("LICIntensity 0 differs from the Surface representation")
    contrast = pic.neighbour_contrast(c)
    # the hue of the pressure colours under the streaks: red against blue dominance kept
    lit = cov & (a.max(axis=2) > 40) & (np.abs(a[:, :, 0] - a[:, :, 2]) > 30)
    hue = float((np.sign(c[:, :, 0] - c[:, :, 2]) == np.sign(a[:, :, 0] - a[:, :, 2]))[lit].mean())
    print("LIC on: neighbour contrast %.1f (Surface %.1f), hue kept on %.4f of %d coloured px; "
          "warnings: %r" % (contrast, pic.neighbour_contrast(a), hue, int(lit.sum()), warning))
    if contrast < 4 or hue < 0.95 or warning not in ("", "None"):
        failures.append("no streaks, the colours lost under them, or a warning")
    if reference:
        st = pic.compare(c, pic.read_png(reference))
        print("against the separate 1-rank run: %s" % st)
        if not pic.stripes_bounds_ok(st):
            failures.append("the image depends on the number of ranks")
    pic.write_verdict(os.path.join(outdir, "foam.ok"), failures, " (%d rank(s))" % ranks)
