# Parallel Surface LIC: a ParaView 5.11 plugin and the VTK modules it is made of.
#
# Layout:
#   RenderPasses/Core  plain C++17 core (no GL/VTK/MPI): noise, CPU reference LIC, image metrics
#   RenderPasses/      VTK module ParallelSurfaceLIC::RenderPasses (the surface-LIC render pass)
#   Filters/           VTK module ParallelSurfaceLIC::Filters (teapot and analytic flow sources)
#   Shaders/           GLSL sources, embedded into the RenderPasses module at build time
#   Plugin/            paraview_add_plugin and the server-manager XML
#   Testing/           Catch2 unit tests, VTK image tests, benchmarks
#
# The plugin description lives in ./paraview.plugin. ParaView's paraview_plugin_build() adds the
# directory that holds the scanned paraview.plugin as a subdirectory, which cannot be the top-level
# directory itself; Plugin/paraview.plugin is a symbolic link to ./paraview.plugin, and that link is
# what gets scanned, so Plugin/ is the plugin's directory while the description stays at the root.
cmake_minimum_required(VERSION 3.12)
project(ParallelSurfaceLIC VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
set(BUILD_SHARED_LIBS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_package(ParaView 5.11 REQUIRED)
find_package(MPI COMPONENTS C CXX)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

option(PSL_BUILD_TESTING "Build the tests and benchmarks" ON)

# The pure C++ core: no GL, VTK or MPI.
add_subdirectory(RenderPasses/Core)

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  psl_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS           ${psl_plugins}
  AUTOLOAD          ${psl_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS_FILE_NAME "psl.plugins.xml"
  ADD_INSTALL_RPATHS ON)

if (PSL_BUILD_TESTING)
  include(CTest)
  enable_testing()
  add_subdirectory(Testing)
endif ()
