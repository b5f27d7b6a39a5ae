"""pvbatch test: arrays that exist on some ranks only (bad input through ParaView).

    mpirun -np N pvbatch --symmetric TestPVBatchPartial.py PLUGIN OUTDIR

On the Wavelet slice, redistributed so that every rank holds a piece, a Programmable Filter adds
1. a colour array "C" on rank 0's piece only: the representation is coloured by it; the image
   must equal the Surface representation's with LICIntensity 0 (the other pieces get the
   mapper's own colour for a missing array, as in the Surface representation), and show streaks
   with the LIC on;
2. the vectors "W" on rank 0's piece only: LIC runs where they exist, the pieces without them are
   drawn as the Surface representation draws them (within 2/255 where rank 0's piece is not); the
   warning naming the ranks without them ("rank 1: ... no point array 'W'") is printed on every
   rank (the log; not asserted here).
Every rank finishes every frame (no hang). Writes OUTDIR/partial.ok only if every check passes.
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
# every rank gets a piece of the slice (the Wavelet's own pieces leave some ranks without one)
spread = RedistributeDataSet(Input=sl)
prog = ProgrammableFilter(Input=spread)
prog.Script = """
import numpy as np
from paraview import vtk
from vtkmodules.vtkParallelCore import vtkMultiProcessController
inp = self.GetInput()
out = self.GetOutput()
out.ShallowCopy(inp)
rank = vtkMultiProcessController.GetGlobalController().GetLocalProcessId()
if rank == 0 and inp.GetNumberOfPoints() > 0:
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    v = vtk_to_numpy(inp.GetPointData().GetArray("V"))
    c = numpy_to_vtk(np.ascontiguousarray(v[:, 0]), deep=1)
    c.SetName("C")
    out.GetPointData().AddArray(c)
    w = numpy_to_vtk(np.ascontiguousarray(v), deep=1)
    w.SetName("W")
    out.GetPointData().AddArray(w)
"""
d = Show(prog, view)


def shot(name):
    return psl_pv_scene.screenshot(view, outdir, name)


# 1. colour by an array on rank 0's piece only
ColorBy(d, ("POINTS", "C"))
lut = GetColorTransferFunction("C")
lut.AutomaticRescaleRangeMode = "Never"
lut.RescaleTransferFunction(-40.0, 40.0)
d.Representation = "Surface"
c_surface = shot("colour_surface")
d.Representation = "Parallel Surface LIC"
d.SelectInputVectors = ["POINTS", "V"]
d.LICIntensity = 0.0
c_plain = shot("colour_plain")
d.LICIntensity = 0.8
c_lic = shot("colour_lic")

# 2. vectors on rank 0's piece only
ColorBy(d, None)
d.Representation = "Surface"
v_surface = shot("vectors_surface")
d.Representation = "Parallel Surface LIC"
d.SelectInputVectors = ["POINTS", "W"]
d.LICIntensity = 0.8
v_lic = shot("vectors_lic")

if root:
    failures = []
    st = pic.compare(pic.read_png(c_surface), pic.read_png(c_plain))
    a, b = pic.read_png(c_surface), pic.read_png(c_plain)
    cov = (a.max(axis=2) > 0) | (b.max(axis=2) > 0)
    within2 = float((np.abs(a - b).max(axis=2)[cov] <= 2).mean())
    print("colour array on rank 0 only, LICIntensity 0 vs Surface: %.4f within 2/255 (%s)" % (
        within2, st))
    if within2 < 0.99:
        failures.append("colouring by a partial array differs from the Surface representation")
    lic = pic.read_png(c_lic)
    contrast = pic.neighbour_contrast(lic)
    print("colour array on rank 0 only, LIC on: neighbour contrast %.1f" % contrast)
    if contrast < 4:
        failures.append("no streaks when colouring by a partial array")
    # vectors on rank 0 only: streaks somewhere, and the rest equals the Surface representation
    a, b = pic.read_png(v_surface), pic.read_png(v_lic)
    cov = (a.max(axis=2) > 0) & (b.max(axis=2) > 0)
    d2 = np.abs(a - b).max(axis=2)
    plain = cov & (d2 <= 2)
    streaked = cov & (d2 > 2)
    print("vectors on rank 0 only: %d px as the Surface representation, %d px with LIC (of %d)" % (
        int(plain.sum()), int(streaked.sum()), int(cov.sum())))
    if ranks > 1 and (plain.sum() < 0.1 * cov.sum() or streaked.sum() < 0.1 * cov.sum()):
        failures.append("vectors on some ranks: expected LIC on rank 0's piece and the plain "
                        "surface elsewhere")
    pic.write_verdict(os.path.join(outdir, "partial.ok"), failures, " (%d rank(s))" % ranks)
