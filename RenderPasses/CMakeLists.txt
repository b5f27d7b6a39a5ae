# VTK module ParallelSurfaceLIC::RenderPasses: the surface-LIC render pass. The GLSL sources in
# Shaders/ are embedded as C strings at build time (vtk_encode_string), one header per shader.
set(psl_shaders
  psl_projection_vs
  psl_projection_fs
  psl_vectors_vs
  psl_vectors_fs
  psl_image_velocity
  psl_vector_volume
  psl_quad_vs
  psl_lic_fs
  psl_pack_fs
  psl_highpass_fs
  psl_antialias_fs
  psl_shade_fs
  psl_count_vs
  psl_count_fs
  psl_composite_fs
  psl_skin_fs)
set(psl_shader_sources)
set(psl_shader_headers)
foreach (shader IN LISTS psl_shaders)
  vtk_encode_string(
    INPUT         "${PROJECT_SOURCE_DIR}/Shaders/${shader}.glsl"
    NAME          "${shader}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND psl_shader_sources "${source}")
  list(APPEND psl_shader_headers "${header}")
endforeach ()

vtk_module_add_module(ParallelSurfaceLIC::RenderPasses
  CLASSES
    vtkParallelSurfaceLICPass
    vtkPSLFrameReport
    vtkPSLParallelSettings
    vtkPSLStripeCompositer
    vtkPSLSurfaceInput
    vtkPSLSurfaceGeometry
  PRIVATE_CLASSES
    vtkPSLProjectionStage
    vtkPSLLICStage
    vtkPSLShadeStage
    vtkPSLPixelCountStage
    vtkPSLRankTransport
    vtkPSLStripeRenderer
    vtkPSLVectorMapper
  SOURCES
    vtkPSLColorVectors.cxx
    vtkPSLGLUtilities.cxx
    vtkPSLParallelFrame.cxx
    vtkParallelSurfaceLICPassDelegate.cxx
    vtkPSLStripeCompositerSortLast.cxx
    vtkPSLTiledScreenshot.cxx
    vtkPSLTranslucentSurfaces.cxx
    ${psl_shader_sources}
  PRIVATE_HEADERS
    vtkPSLColorVectors.h
    vtkPSLGLUtilities.h
    vtkPSLParallelFrame.h
    vtkParallelSurfaceLICPassInternals.h
    vtkPSLStripeCompositerInternals.h
    vtkPSLTiledScreenshot.h
    vtkPSLTranslucentSurfaces.h
    ${psl_shader_headers})
# psl_core is static: linked into the module, not part of its exported interface
vtk_module_link(ParallelSurfaceLIC::RenderPasses PRIVATE "$<BUILD_INTERFACE:psl_core>")
# The Core headers are the module's own (no public header includes one); the tests, benchmarks and
# the plugin in this tree read them through the build interface.
vtk_module_include(ParallelSurfaceLIC::RenderPasses
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Core>")
