# ParallelSurfaceLIC::Filters: the teapot and analytic-flow sources. The pure C++17 cores in Core/
# (no VTK) are compiled into the module but not installed or wrapped.
vtk_module_add_module(ParallelSurfaceLIC::Filters
  CLASSES
    vtkPSLTeapotSource
    vtkPSLFlowSource
  SOURCES
    Core/psl_teapot.cxx
    Core/psl_flowfields.cxx
  PRIVATE_HEADERS
    Core/psl_teapot.h
    Core/psl_flowfields.h)
