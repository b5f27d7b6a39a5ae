"""pvbatch test: the plugin loads with LoadPlugin(path) and its sources work, also on MPI ranks.

    [mpirun -np N] pvbatch TestPluginSources.py PLUGIN_PATH

Checks the teapot's triangle count (64 r^2 - 8 r with the bottom, for any number of ranks), that the
analytic flow source produces the requested whole extent with a 3-component "Velocity" array, and
that on several ranks the pieces are split (each rank generates only its own sub-extent).
"""
import sys

from paraview.simple import *  # noqa: F401,F403

plugin = sys.argv[1]
LoadPlugin(plugin, remote=False, ns=globals())

teapot = TeapotPSL(Resolution=6)
teapot.UpdatePipeline()
info = teapot.GetDataInformation()
ncells = info.GetNumberOfCells()
expect = 64 * 6 * 6 - 8 * 6
assert ncells == expect, "teapot: %d triangles, expected %d" % (ncells, expect)
assert teapot.PointData["Normals"].GetNumberOfComponents() == 3

flow = AnalyticFlowPSL(FieldType=0, WholeExtent=[0, 31, 0, 31, 0, 31])
flow.UpdatePipeline()
finfo = flow.GetDataInformation()
from paraview.modules.vtkRemotingCore import vtkProcessModule
pm = vtkProcessModule.GetProcessModule()
nranks = pm.GetNumberOfLocalPartitions()
rank = pm.GetPartitionId()
# pieces of an image share one boundary sample layer: the sum over ranks counts those twice
npts = finfo.GetNumberOfPoints()
assert 32 ** 3 <= npts <= 32 ** 3 + (nranks - 1) * 32 * 32, npts
arr = flow.PointData["Velocity"]
assert arr.GetNumberOfComponents() == 3
lo, hi = arr.GetRange(-1)
assert 0.0 < hi < 1e6, (lo, hi)

# per-rank piece: each rank generates only its sub-extent
if nranks > 1:
    alg = flow.GetClientSideObject()
    out = alg.GetOutputDataObject(0)
    n_local = out.GetNumberOfPoints()
    assert 0 < n_local < 32 ** 3, "rank %d holds %d points (not a sub-extent)" % (rank, n_local)
print("rank %d/%d: plugin sources OK (teapot %d triangles, flow %d points)" %
      (rank, nranks, ncells, finfo.GetNumberOfPoints()))
