# The ParaView plugin: the VTK modules (sources, the render pass, the "Parallel Surface LIC"
# representation) plus the server-manager XML that exposes them. Representation.xml is generated
# by make_representation_xml.py.
paraview_add_plugin(ParallelSurfaceLIC
  VERSION "${PROJECT_VERSION}"
  MODULES
    ParallelSurfaceLIC::Filters
    ParallelSurfaceLIC::RenderPasses
    ParallelSurfaceLIC::Representation
  MODULE_FILES
    "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
    "${PROJECT_SOURCE_DIR}/RenderPasses/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  SERVER_MANAGER_XML
    Sources.xml
    Representation.xml
  XML_DOCUMENTATION OFF)
