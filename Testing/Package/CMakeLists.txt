# A VTK application outside the project's tree that uses the installed render pass:
#   cmake -S Testing/Package -B consumer -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.12)
project(PSLConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(ParallelSurfaceLIC REQUIRED)
find_package(ParaView REQUIRED) # the VTK modules the scene uses
add_executable(psl_consumer psl_consumer.cxx)
target_link_libraries(psl_consumer PRIVATE
  ParallelSurfaceLIC::RenderPasses
  ParallelSurfaceLIC::Filters
  VTK::FiltersCore
  VTK::FiltersSources
  VTK::IOImage
  VTK::ImagingCore
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS psl_consumer MODULES VTK::RenderingOpenGL2)
