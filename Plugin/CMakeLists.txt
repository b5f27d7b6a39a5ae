# The ParaView plugin: the VTK modules (sources and the render pass, built by the top level, and
# the "Parallel Surface LIC" representation, built here) plus the server-manager XML that exposes
# them. Representation.xml is generated
# by make_representation_xml.py.
paraview_add_plugin(ParallelSurfaceLIC
  VERSION "${PROJECT_VERSION}"
  MODULES
    ParallelSurfaceLIC::Filters
    ParallelSurfaceLIC::RenderPasses
    ParallelSurfaceLIC::Representation
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  SERVER_MANAGER_XML
    Sources.xml
    Representation.xml
  # on several pvbatch/Catalyst ranks, ParaView's per-rank X display test can deadlock the first
  # render: the plugin skips it there (vtkPSLPluginStartup.h)
  INITIALIZERS
    vtkPSLPluginStartup::SkipXDisplayTestInParallelBatch
  EXTRA_INCLUDES
    vtkPSLPluginStartup.h
  XML_DOCUMENTATION OFF)
