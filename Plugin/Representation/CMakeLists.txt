# The "Parallel Surface LIC" representation: ParaView's geometry representation whose surface is
# drawn by the view's vtkParallelSurfaceLICPass.
vtk_module_add_module(ParallelSurfaceLIC::Representation
  CLASSES
    vtkPSLPluginStartup
    vtkPSLRepresentation
    vtkPSLViewPass)
