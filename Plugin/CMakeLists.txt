# The ParaView plugin: the two VTK modules plus the server-manager XML that exposes them.
paraview_add_plugin(ParallelSurfaceLIC
  VERSION "${PROJECT_VERSION}"
  MODULES
    ParallelSurfaceLIC::Filters
    ParallelSurfaceLIC::RenderPasses
  MODULE_FILES
    "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
    "${PROJECT_SOURCE_DIR}/RenderPasses/vtk.module"
  SERVER_MANAGER_XML
    Sources.xml
  XML_DOCUMENTATION OFF)
