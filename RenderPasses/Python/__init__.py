"""Parallel Surface LIC for VTK Python: the surface-LIC render pass and the project's sources.

    from parallelsurfacelic import vtkParallelSurfaceLICPass
    lic = vtkParallelSurfaceLICPass()
    lic.AddLICProp(actor)
    lic.SetVectorArrayName("Velocity")
    renderer.SetPass(lic)

The classes are built on the VTK of the ParaView the plugin was built with: import them in
pvpython or pvbatch (or a Python whose vtkmodules are that ParaView's).
"""
from .PSLRenderPasses import *  # noqa: F401,F403
from .PSLFilters import *  # noqa: F401,F403
