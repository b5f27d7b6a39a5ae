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

# The VTK modules users can build on (the render pass, the sources), built and installed as a
# CMake package: find_package(ParallelSurfaceLIC) gives ParallelSurfaceLIC::RenderPasses and
# ParallelSurfaceLIC::Filters, headers under include/ParallelSurfaceLIC. The libraries live in the
# plugin's folder, where the plugin finds them next to itself.
set(psl_plugin_subdir "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
set(psl_module_dir "${CMAKE_INSTALL_LIBDIR}/${psl_plugin_subdir}/ParallelSurfaceLIC")
set(psl_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/ParallelSurfaceLIC")
vtk_module_scan(
  MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/RenderPasses/vtk.module"
                   "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES  ParallelSurfaceLIC::RenderPasses ParallelSurfaceLIC::Filters
  PROVIDES_MODULES psl_modules
  HIDE_MODULES_FROM_CACHE ON)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${psl_module_dir}")
vtk_module_build(
  MODULES             ${psl_modules}
  PACKAGE             ParallelSurfaceLICModules
  INSTALL_EXPORT      ParallelSurfaceLIC
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/ParallelSurfaceLIC"
  LIBRARY_DESTINATION "${psl_module_dir}"
  ARCHIVE_DESTINATION "${psl_module_dir}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  CMAKE_DESTINATION   "${psl_cmake_dir}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
include(CMakePackageConfigHelpers)
configure_package_config_file(Plugin/ParallelSurfaceLICConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${psl_cmake_dir}/ParallelSurfaceLICConfig.cmake"
  INSTALL_DESTINATION "${psl_cmake_dir}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${psl_cmake_dir}/ParallelSurfaceLICConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(
  FILES "${CMAKE_BINARY_DIR}/${psl_cmake_dir}/ParallelSurfaceLICConfig.cmake"
        "${CMAKE_BINARY_DIR}/${psl_cmake_dir}/ParallelSurfaceLICConfigVersion.cmake"
  DESTINATION "${psl_cmake_dir}")

# Python: `from parallelsurfacelic import vtkParallelSurfaceLICPass` in pvpython (or any Python
# that imports ParaView's vtkmodules), with PYTHONPATH at ${psl_python_dir} of the build or the
# install prefix.
option(PSL_WRAP_PYTHON "Wrap the VTK modules for Python (package parallelsurfacelic)" ON)
if (PSL_WRAP_PYTHON AND TARGET VTK::Python)
  find_package(Python3 3 REQUIRED COMPONENTS Interpreter Development)
  vtk_module_python_default_destination(psl_python_dir)
  vtk_module_wrap_python(
    MODULES             ${psl_modules}
    TARGET              ParallelSurfaceLIC::Python
    PYTHON_PACKAGE      parallelsurfacelic
    MODULE_DESTINATION  "${psl_python_dir}"
    LIBRARY_DESTINATION "${psl_module_dir}"
    CMAKE_DESTINATION   "${psl_cmake_dir}"
    INSTALL_HEADERS     OFF
    BUILD_STATIC        OFF)
  configure_file(RenderPasses/Python/__init__.py
    "${CMAKE_BINARY_DIR}/${psl_python_dir}/parallelsurfacelic/__init__.py" COPYONLY)
  install(FILES RenderPasses/Python/__init__.py
    DESTINATION "${psl_python_dir}/parallelsurfacelic")
endif ()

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
  LIBRARY_SUBDIRECTORY "${psl_plugin_subdir}"
  INSTALL_HEADERS   OFF
  PLUGINS_FILE_NAME "psl.plugins.xml"
  ADD_INSTALL_RPATHS ON)

if (PSL_BUILD_TESTING)
  include(CTest)
  enable_testing()
  add_subdirectory(Testing)
endif ()
