# psl_core: the plain C++17 core of the project (no GL, VTK or MPI). Unit-tested with Catch2.
add_library(psl_core STATIC
  psl_noise.cxx
  psl_mask.cxx
  psl_lic_reference.cxx
  psl_stripes.cxx
  psl_tile_codec.cxx
  psl_coverage.cxx
  psl_bricks.cxx
  psl_contrast.cxx
  psl_pixel_balancer.cxx
  psl_frame_settings.cxx
  psl_field.cxx
  psl_rank_report.cxx
  psl_stripe_image.cxx
  psl_stripe_balancing.cxx
  psl_stage_plan.cxx
  psl_progressive.cxx
  psl_shared_varyings.cxx
  psl_tiles.cxx)
target_include_directories(psl_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(psl_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(psl_core PRIVATE -Wall -Wextra)
endif ()
# LZ4 for the stripe/tile codec (Debian liblz4-dev)
find_library(PSL_LZ4_LIBRARY NAMES lz4 REQUIRED)
find_path(PSL_LZ4_INCLUDE_DIR NAMES lz4.h REQUIRED)
target_include_directories(psl_core PRIVATE "${PSL_LZ4_INCLUDE_DIR}")
target_link_libraries(psl_core PUBLIC "${PSL_LZ4_LIBRARY}")
# zlib's crc32 for the codec's checksum
find_package(ZLIB REQUIRED)
target_link_libraries(psl_core PUBLIC ZLIB::ZLIB)

# Image error metrics of the tests and benchmarks (RMS, PSNR, block motion): not linked into the
# shipped module.
add_library(psl_metrics STATIC psl_image_metrics.cxx)
target_link_libraries(psl_metrics PUBLIC psl_core)
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(psl_metrics PRIVATE -Wall -Wextra)
endif ()
