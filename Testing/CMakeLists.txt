# Tests: Catch2 unit tests of the pure core, GPU tests against the CPU reference, image regression
# tests against the baselines in Data/Baselines. GPU tests need a display: scripts/test runs ctest
# under Xvfb (llvmpipe).
find_package(Catch2 2 REQUIRED)

set(psl_vtk_test_modules
  VTK::RenderingOpenGL2
  VTK::InteractionStyle
  VTK::IOImage
  VTK::IOXML
  VTK::ImagingCore
  VTK::FiltersCore
  VTK::FiltersSources
  VTK::RenderingCore)

# ---- unit tests (no GL) ----
add_executable(psl_unit_tests
  Cxx/TestMain.cxx
  Cxx/TestCore.cxx
  Cxx/TestCoreFilters.cxx
  Cxx/TestStripes.cxx
  Cxx/TestTileCodec.cxx
  Cxx/TestBricks.cxx
  Cxx/TestContrast.cxx
  Cxx/TestSharedVaryings.cxx
  Cxx/TestPixelBalancer.cxx
  Cxx/TestFrameData.cxx)
target_include_directories(psl_unit_tests PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core")
target_link_libraries(psl_unit_tests PRIVATE psl_core psl_metrics Catch2::Catch2 ParallelSurfaceLIC::Filters)
add_test(NAME psl.unit COMMAND psl_unit_tests)
# the representation's XML and its C++ settings list are generated from one table: up to date?
find_program(PSL_PYTHON3 NAMES python3)
if (PSL_PYTHON3)
  add_test(NAME psl.plugin.generated
    COMMAND "${PSL_PYTHON3}" "${PROJECT_SOURCE_DIR}/Plugin/make_representation_xml.py" --check)
endif ()

# ---- the compositer alone (no GL): vtkDummyController, then 2 and 3 MPI ranks ----
# The MPI launcher and its flags come from find_package(MPI) (MPIEXEC_EXECUTABLE,
# MPIEXEC_NUMPROC_FLAG, MPIEXEC_PREFLAGS); PSL_MPIEXEC_EXTRA_FLAGS adds what Open MPI needs on the
# test machines (root in a container, more ranks than cores).
find_package(MPI COMPONENTS C)
set(PSL_MPIEXEC "${MPIEXEC_EXECUTABLE}")
if (NOT MPIEXEC_NUMPROC_FLAG)
  set(MPIEXEC_NUMPROC_FLAG -np)
endif ()
set(PSL_MPIEXEC_EXTRA_FLAGS "--allow-run-as-root;--oversubscribe" CACHE STRING
  "Flags of the MPI launcher after MPIEXEC_PREFLAGS (Open MPI as root, oversubscribed)")
set(psl_mpi_flags ${MPIEXEC_PREFLAGS} ${PSL_MPIEXEC_EXTRA_FLAGS})
add_executable(TestStripeCompositer Cxx/TestStripeCompositer.cxx)
target_link_libraries(TestStripeCompositer PRIVATE ParallelSurfaceLIC::RenderPasses psl_core
  VTK::ParallelCore VTK::ParallelMPI)
add_test(NAME psl.compositer.dummy COMMAND TestStripeCompositer --dummy)
if (PSL_MPIEXEC)
  foreach (np IN ITEMS 2 3)
    add_test(NAME psl.compositer.np${np}
      COMMAND "${PSL_MPIEXEC}" ${psl_mpi_flags} ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:TestStripeCompositer>)
    set_tests_properties(psl.compositer.np${np} PROPERTIES TIMEOUT 120)
  endforeach ()
endif ()

# ---- GPU tests ----
# the test scenes and the pass's testing interface (vtkPSLPassTesting: fault injection, captured
# intermediates, stripes set by hand), which only the tests and benchmarks are built with
add_library(psl_test_scenes STATIC Cxx/PSLTestScenes.cxx Cxx/vtkPSLPassTesting.cxx)
target_include_directories(psl_test_scenes PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Cxx"
  PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core")
target_link_libraries(psl_test_scenes
  PUBLIC ParallelSurfaceLIC::RenderPasses ParallelSurfaceLIC::Filters psl_core psl_metrics
         ${psl_vtk_test_modules}
  PRIVATE VTK::glew VTK::opengl VTK::ParallelCore)
vtk_module_autoinit(TARGETS psl_test_scenes MODULES ${psl_vtk_test_modules})

# the GPU tests' processes open the X display; one that loses the connection race with another
# test's is run again (Testing/Cxx/retry_x.sh; any other failure is final)
set(PSL_X_RETRY sh "${CMAKE_CURRENT_SOURCE_DIR}/Cxx/retry_x.sh")
set(psl_baselines "${PROJECT_SOURCE_DIR}/Data/Baselines")
set(psl_test_output "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${psl_test_output}")

# a GPU test program Cxx/EXE.cxx run on each test scene as NAME.<scene> (the rest: its arguments)
function (psl_add_scene_test name exe)
  add_executable(${exe} Cxx/${exe}.cxx)
  target_link_libraries(${exe} PRIVATE psl_test_scenes)
  foreach (scene IN ITEMS teapot slice)
    add_test(NAME ${name}.${scene}
      COMMAND ${PSL_X_RETRY} $<TARGET_FILE:${exe}> --scene ${scene} ${ARGN})
  endforeach ()
endfunction ()

psl_add_scene_test(psl.reference TestSurfaceLICReference --output "${psl_test_output}")
# the animated LIC: periodic in the phase, its texture moving along the flow
psl_add_scene_test(psl.animated TestSurfaceLICAnimated)
# the oriented LIC: a still direction cue (reversing the flow changes it, not a symmetric kernel)
psl_add_scene_test(psl.oriented TestSurfaceLICOriented)

add_executable(TestSurfaceLICImage Cxx/TestSurfaceLICImage.cxx)
target_link_libraries(TestSurfaceLICImage PRIVATE psl_test_scenes)
foreach (scene IN ITEMS teapot slice)
  add_test(NAME psl.image.${scene}
    COMMAND ${PSL_X_RETRY} $<TARGET_FILE:TestSurfaceLICImage> --scene ${scene}
      --baseline "${psl_baselines}/TestSurfaceLIC_${scene}.png"
      --output "${psl_test_output}/TestSurfaceLIC_${scene}.png")
endforeach ()

psl_add_scene_test(psl.stripes TestSurfaceLICStripes)

# several renderers in one window (side by side, a 2x2 grid), each with its own pass: each
# viewport equals a separate render of its size
add_executable(TestSurfaceLICViewports Cxx/TestSurfaceLICViewports.cxx)
target_link_libraries(TestSurfaceLICViewports PRIVATE psl_test_scenes)
add_test(NAME psl.viewports
  COMMAND ${PSL_X_RETRY} $<TARGET_FILE:TestSurfaceLICViewports> --output "${psl_test_output}")

# the LIC stage on its own, against the CPU reference (and a stripe against the whole image)
add_executable(TestStages Cxx/TestStages.cxx)
target_link_libraries(TestStages PRIVATE psl_test_scenes)
add_test(NAME psl.stages COMMAND ${PSL_X_RETRY} $<TARGET_FILE:TestStages>)

# the projection stage on its own: coverage, depth and image-space vectors against the CPU
add_executable(TestProjectionStage Cxx/TestProjectionStage.cxx)
target_link_libraries(TestProjectionStage PRIVATE psl_test_scenes)
add_test(NAME psl.stages.projection COMMAND ${PSL_X_RETRY} $<TARGET_FILE:TestProjectionStage>)

add_executable(TestSurfaceLICBadInput Cxx/TestSurfaceLICBadInput.cxx)
target_link_libraries(TestSurfaceLICBadInput PRIVATE psl_test_scenes)
add_test(NAME psl.badinput COMMAND ${PSL_X_RETRY} $<TARGET_FILE:TestSurfaceLICBadInput>)

add_executable(TestSurfaceLICStability Cxx/TestSurfaceLICStability.cxx)
target_include_directories(TestSurfaceLICStability PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core")
target_link_libraries(TestSurfaceLICStability PRIVATE psl_test_scenes)
add_test(NAME psl.stability COMMAND ${PSL_X_RETRY} $<TARGET_FILE:TestSurfaceLICStability>)

# ---- sort-first stripes across MPI ranks ----
add_executable(TestSurfaceLICMPI Cxx/TestSurfaceLICMPI.cxx)
target_link_libraries(TestSurfaceLICMPI PRIVATE psl_test_scenes VTK::ParallelMPI)
# mpirun for the ParaView tests: the display travels to every rank
set(PSL_MPIEXEC_LAUNCH "${PSL_MPIEXEC}" ${psl_mpi_flags} -x DISPLAY)
# each rank of a ParaView test opens the X display a little after the previous one
set(PSL_STAGGER sh "${CMAKE_CURRENT_SOURCE_DIR}/Python/stagger.sh")
# psl_add_mpi_lic_test(NAME NP ARGS...): TestSurfaceLICMPI on NP ranks; a hang is a failure
function (psl_add_mpi_lic_test name np)
  add_test(NAME ${name}
    COMMAND ${PSL_X_RETRY} "${PSL_MPIEXEC}" ${psl_mpi_flags} ${MPIEXEC_NUMPROC_FLAG} ${np}
            $<TARGET_FILE:TestSurfaceLICMPI>
            ${ARGN})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
endfunction ()
if (PSL_MPIEXEC)
  foreach (np IN ITEMS 1 2 3 4)
    foreach (scene IN ITEMS teapot slice)
      psl_add_mpi_lic_test(psl.mpi.np${np}.${scene} ${np} --scene ${scene})
    endforeach ()
  endforeach ()
endif ()

# ---- faults and bad input on 1-3 ranks: every stage failing on one rank, bad vectors on one rank,
# empty ranks (issue: error against run time, stability, bad input, no hangs) ----
add_executable(TestSurfaceLICFaults Cxx/TestSurfaceLICFaults.cxx)
target_link_libraries(TestSurfaceLICFaults PRIVATE psl_test_scenes VTK::ParallelMPI)
if (PSL_MPIEXEC)
  foreach (np IN ITEMS 1 2 3)
    add_test(NAME psl.mpi.faults.np${np}
      COMMAND ${PSL_X_RETRY} "${PSL_MPIEXEC}" ${psl_mpi_flags} ${MPIEXEC_NUMPROC_FLAG} ${np}
              $<TARGET_FILE:TestSurfaceLICFaults>)
    set_tests_properties(psl.mpi.faults.np${np} PROPERTIES TIMEOUT 180)
  endforeach ()
endif ()

# ---- ranks on simulated hosts (scripts/bench hosts, short): one network namespace per rank,
# links shaped to 1 and 10 Gbit/s, Open MPI over TCP; the seam, fault and bricked tests at 4 ranks
# across the namespaces and the link replay within 25% of bytes / link rate. Needs root (skipped
# otherwise); serial, since it times the links and gives the replay real-time priority ----
if (PSL_MPIEXEC)
  add_test(NAME psl.hosts.np4
    COMMAND ${CMAKE_COMMAND} -E env PSL_SKIP_BUILD=1 "PSL_BUILD=${CMAKE_BINARY_DIR}"
            bash "${PROJECT_SOURCE_DIR}/scripts/bench" hosts "${psl_test_output}/hosts"
            --ranks 4 --frames 12 --check)
  set_tests_properties(psl.hosts.np4 PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endif ()

# ---- bricked vector field: each rank holds only its brick; sort-last compositing into stripes;
# the enhanced LIC (two passes): seam-free across stripes and bricks with the same bounds ----
if (PSL_MPIEXEC)
  foreach (scene IN ITEMS teapot slice)
    foreach (np IN ITEMS 2 3 4)
      psl_add_mpi_lic_test(psl.mpi.bricked.np${np}.${scene} ${np} --scene ${scene} --bricked)
    endforeach ()
    foreach (np IN ITEMS 3 4)
      psl_add_mpi_lic_test(psl.mpi.enhanced.np${np}.${scene} ${np} --scene ${scene} --enhanced)
    endforeach ()
    psl_add_mpi_lic_test(psl.mpi.enhanced.antialias.np4.${scene} 4 --scene ${scene} --enhanced
                         --antialias 2)
    psl_add_mpi_lic_test(psl.mpi.antialias.np3.${scene} 3 --scene ${scene} --antialias 2)
    psl_add_mpi_lic_test(psl.mpi.noise.np3.${scene} 3 --scene ${scene} --perlin-noise)
    psl_add_mpi_lic_test(psl.mpi.mask.np3.${scene} 3 --scene ${scene} --mask 0.05)
    # the animated kernel at a phase between frames, with and without the enhanced LIC
    psl_add_mpi_lic_test(psl.mpi.animated.np3.${scene} 3 --scene ${scene} --kernel 2 --phase 0.37)
    psl_add_mpi_lic_test(psl.mpi.animated.enhanced.np4.${scene} 4 --scene ${scene} --kernel 2
                         --phase 2.81 --enhanced)
    # the oriented kernel (EnhancedLIC on: not run for it) over its droplets
    psl_add_mpi_lic_test(psl.mpi.oriented.np3.${scene} 3 --scene ${scene} --kernel 3 --enhanced)
  endforeach ()
  psl_add_mpi_lic_test(psl.mpi.enhanced.bricked.np3.teapot 3 --scene teapot --bricked --enhanced)
  psl_add_mpi_lic_test(psl.mpi.mask.bricked.np3.teapot 3 --scene teapot --bricked --mask 0.05)
endif ()

# ---- benchmarks and demo (not tests) ----
add_executable(psl_bench Benchmarks/BenchSurfaceLIC.cxx)
target_link_libraries(psl_bench PRIVATE psl_test_scenes)
# the projection stage's own geometry path against the actor's mapper with shader replacements
add_executable(psl_bench_properties Benchmarks/BenchProperties.cxx)
target_link_libraries(psl_bench_properties PRIVATE psl_test_scenes)
add_executable(psl_bench_projection Benchmarks/BenchProjection.cxx)
target_link_libraries(psl_bench_projection PRIVATE psl_test_scenes VTK::opengl)
add_executable(psl_bench_stripes Benchmarks/BenchStripesMPI.cxx Benchmarks/LinkReplay.cxx)
target_link_libraries(psl_bench_stripes PRIVATE psl_test_scenes VTK::ParallelMPI)
add_executable(psl_soak Benchmarks/SoakMPI.cxx)
target_link_libraries(psl_soak PRIVATE psl_test_scenes VTK::ParallelMPI VTK::opengl)
add_executable(psl_accuracy_report Benchmarks/AccuracyReport.cxx)
target_include_directories(psl_accuracy_report PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core")
target_link_libraries(psl_accuracy_report PRIVATE psl_test_scenes)
add_executable(psl_demo Benchmarks/DemoTeapot.cxx)
target_link_libraries(psl_demo PRIVATE psl_test_scenes)
# the ParaView scaling benchmark's MPI meter (LD_PRELOAD into pvbatch: CPU time inside MPI calls
# and bytes sent, per rank)
if (TARGET MPI::MPI_C)
  add_library(psl_mpi_meter SHARED Benchmarks/psl_mpi_meter.c)
  target_link_libraries(psl_mpi_meter PRIVATE MPI::MPI_C ${CMAKE_DL_LIBS})
  set_target_properties(psl_mpi_meter PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
endif ()

# ---- the ParaView plugin: LoadPlugin in pvbatch, 1 and 2 MPI ranks ----
find_program(PSL_PVBATCH pvbatch)
set(psl_plugin_file
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/ParallelSurfaceLIC/ParallelSurfaceLIC.so")
if (PSL_PVBATCH)
  add_test(NAME psl.plugin.pvbatch
    COMMAND "${PSL_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPluginSources.py"
            "${psl_plugin_file}")
  if (PSL_MPIEXEC)
    add_test(NAME psl.plugin.pvbatch.mpi2
      COMMAND "${PSL_MPIEXEC}" ${psl_mpi_flags} ${MPIEXEC_NUMPROC_FLAG} 2 "${PSL_PVBATCH}"
              "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPluginSources.py" "${psl_plugin_file}")
  endif ()
endif ()

# ---- the ParaView GUI loads the plugin (paraview --script under Xvfb) ----
find_program(PSL_PARAVIEW paraview)
if (PSL_PARAVIEW)
  set(psl_gui_png "${psl_test_output}/TestPluginGUI.png")
  add_test(NAME psl.plugin.gui
    COMMAND sh -c "rm -f '${psl_gui_png}.ok' && '${PSL_PARAVIEW}' --script='${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPluginGUI.py' --exit; test -f '${psl_gui_png}.ok'")
  set_tests_properties(psl.plugin.gui PROPERTIES
    ENVIRONMENT "PSL_PLUGIN=${psl_plugin_file};PSL_OUTPUT=${psl_gui_png}")
endif ()

# ---- the "Parallel Surface LIC" representation in ParaView (issue: ParaView integration) ----
# pvbatch on 1 rank (Python property names and defaults, baseline), on 3 ranks with distributed
# and with replicated surfaces (against the one-rank LIC of the same session, the baselines),
# client/server (mpirun -np 3 pvserver + pvpython), and the GUI. The verdict of a ParaView
# script is a file (OUT.png.ok): sys.exit() in pvbatch crashes ParaView 5.11's teardown. A run
# that failed only because a rank lost the race for the X display is repeated (retry_x_race.sh).
# pvbatch runs --symmetric on several ranks: ParaView 5.11's satellites sometimes miss the first
# render's start in the default mode on this machine (a hang in IceT's set-up, plain ParaView
# too: seen in about 1 of 4 runs of a sphere on 3 ranks).
find_program(PSL_PVPYTHON pvpython)
find_program(PSL_PVSERVER pvserver)
set(psl_pv_dir "${CMAKE_CURRENT_SOURCE_DIR}/Python")
set(psl_baselines "${PROJECT_SOURCE_DIR}/Data/Baselines")
# the launcher of a pvbatch test on np ranks: nothing for one rank, else mpiexec (into `out`)
function (psl_pv_launch np out)
  if (np EQUAL 1)
    set(${out} "" PARENT_SCOPE)
  else ()
    set(${out} ${PSL_MPIEXEC_LAUNCH} ${MPIEXEC_NUMPROC_FLAG} ${np} ${PSL_STAGGER} PARENT_SCOPE)
  endif ()
endfunction ()
function (psl_pv_test name out)
  add_test(NAME ${name}
    COMMAND sh "${psl_pv_dir}/retry_x_race.sh" "${out}.ok" ${ARGN})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
endfunction ()
if (PSL_PVBATCH)
  # The image must not depend on the number of ranks: every parallel run is compared with a
  # separate 1-rank run of the same scene (the np1 tests' images, a fixture), within the stripes
  # bounds, for both scenes (the teapot with a sphere, and a slice of a Wavelet), Distributed and
  # Replicated, on 2, 3 and 4 ranks.
  foreach (scene IN ITEMS teapot slice)
    if (scene STREQUAL "teapot")
      set(psl_pv1 "${psl_test_output}/pv_lic_np1.png")
      set(psl_np1_name psl.pv.pvbatch.np1)
      set(psl_np1_extra --baseline "${psl_baselines}/pv_lic_teapot_np1.png")
    else ()
      set(psl_pv1 "${psl_test_output}/pv_lic_${scene}_np1.png")
      set(psl_np1_name psl.pv.pvbatch.np1.${scene})
      set(psl_np1_extra)
    endif ()
    psl_pv_test(${psl_np1_name} "${psl_pv1}"
      "${PSL_PVBATCH}" "${psl_pv_dir}/TestPVBatchLIC.py" "${psl_plugin_file}" "${psl_pv1}"
      --scene ${scene} ${psl_np1_extra})
    set_tests_properties(${psl_np1_name} PROPERTIES FIXTURES_SETUP psl_pv1_${scene})
    if (PSL_MPIEXEC)
      foreach (np IN ITEMS 2 3 4)
        foreach (delivery IN ITEMS Distributed Replicated)
          string(TOLOWER "${delivery}" d)
          set(psl_pvn "${psl_test_output}/pv_lic_${scene}_np${np}_${d}.png")
          set(psl_extra)
          set(psl_name psl.pv.pvbatch.np${np}.${scene}.${d})
          if (scene STREQUAL "teapot" AND np EQUAL 3)
            # (the names of the tests before the slice scene was added)
            set(psl_name psl.pv.pvbatch.np3.${d})
            set(psl_pvn "${psl_test_output}/pv_lic_np3_${d}.png")
            set(psl_extra --self-reference --baseline "${psl_baselines}/pv_lic_teapot_np1.png")
          endif ()
          psl_pv_test(${psl_name} "${psl_pvn}"
            ${PSL_MPIEXEC_LAUNCH} ${MPIEXEC_NUMPROC_FLAG} ${np} ${PSL_STAGGER} "${PSL_PVBATCH}" --symmetric
            "${psl_pv_dir}/TestPVBatchLIC.py" "${psl_plugin_file}" "${psl_pvn}"
            --scene ${scene} --delivery ${delivery} --reference "${psl_pv1}" ${psl_extra})
          set_tests_properties(${psl_name} PROPERTIES FIXTURES_REQUIRED psl_pv1_${scene})
        endforeach ()
      endforeach ()
    endif ()
  endforeach ()
  if (PSL_MPIEXEC)
    # ParaView's colours and lighting under the LIC: every colouring against the Surface
    # representation of the same display, 1 and 3 ranks
    foreach (np IN ITEMS 1 3)
      set(psl_colors "${psl_test_output}/pv_colors_np${np}")
      psl_pv_launch(${np} psl_launch)
      psl_pv_test(psl.pv.pvbatch.colors.np${np} "${psl_colors}/colors"
        ${psl_launch} "${PSL_PVBATCH}" --symmetric "${psl_pv_dir}/TestPVBatchColors.py"
        "${psl_plugin_file}" "${psl_colors}")
      # a script written for the built-in Surface LIC: every property it sets reaches ours and
      # changes the image; a setting without an effect is named in the warning and the plan
      set(psl_compat "${psl_test_output}/pv_compat_np${np}")
      psl_pv_test(psl.pv.pvbatch.compat.np${np} "${psl_compat}/compat"
        ${psl_launch} "${PSL_PVBATCH}" --symmetric "${psl_pv_dir}/TestPVBatchCompat.py"
        "${psl_plugin_file}" "${psl_compat}")
      # ParaView behaviours: two LIC representations in a view, a split layout, switching
      # representations, Hide/Show, screenshots at 2x and transparent, a time series, a state file
      set(psl_beh "${psl_test_output}/pv_behaviours_np${np}")
      psl_pv_test(psl.pv.pvbatch.behaviours.np${np} "${psl_beh}/behaviours"
        ${psl_launch} "${PSL_PVBATCH}" --symmetric "${psl_pv_dir}/TestPVBatchBehaviours.py"
        "${psl_plugin_file}" "${psl_beh}")
      # data that is not only polygons with the vectors: a multiblock with a block lacking them,
      # colouring by an array on some blocks, polygons and lines in one polydata, a Calculator
      # making the vectors on some ranks only
      set(psl_mixed "${psl_test_output}/pv_mixed_np${np}")
      psl_pv_test(psl.pv.pvbatch.mixed.np${np} "${psl_mixed}/mixed"
        ${psl_launch} "${PSL_PVBATCH}" --symmetric "${psl_pv_dir}/TestPVBatchMixed.py"
        "${psl_plugin_file}" "${psl_mixed}")
    endforeach ()
    # psl_pv_rank_pair(NAME SCRIPT TAG OK ARGS...): NAME.np1 (pvbatch, OUTDIR pv_TAG_np1) and
    # NAME.np3 (3 ranks, --symmetric, OUTDIR pv_TAG_np3, the 1-rank OUTDIR as the last argument);
    # ARGS follow OUTDIR; OK is the verdict file's name in OUTDIR
    function (psl_pv_rank_pair name script tag ok)
      set(o1 "${psl_test_output}/pv_${tag}_np1")
      set(o3 "${psl_test_output}/pv_${tag}_np3")
      psl_pv_test(${name}.np1 "${o1}/${ok}"
        "${PSL_PVBATCH}" "${psl_pv_dir}/${script}" "${psl_plugin_file}" "${o1}" ${ARGN})
      set_tests_properties(${name}.np1 PROPERTIES FIXTURES_SETUP ${name}.reference)
      psl_pv_test(${name}.np3 "${o3}/${ok}"
        ${PSL_MPIEXEC_LAUNCH} ${MPIEXEC_NUMPROC_FLAG} 3 ${PSL_STAGGER} "${PSL_PVBATCH}" --symmetric
        "${psl_pv_dir}/${script}" "${psl_plugin_file}" "${o3}" ${ARGN} "${o1}")
      set_tests_properties(${name}.np3 PROPERTIES FIXTURES_REQUIRED ${name}.reference)
    endfunction ()
    # the view's FXAA (ParaView's default) with our representation shown: other geometry and the
    # LIC surfaces' silhouettes anti-aliased as with the Surface representation; 3 ranks against
    # the separate 1-rank run (FXAA after the stripes are assembled)
    foreach (scene IN ITEMS teapot slice)
      psl_pv_rank_pair(psl.pv.pvbatch.fxaa.${scene} TestPVBatchFXAA.py fxaa_${scene} fxaa ${scene})
    endforeach ()
    # ColorMode Lightness keeps the colour map's chroma under the streaks; the look of Blend,
    # Multiply and Lightness against the built-in and the Surface representation (1 and 3 ranks)
    psl_pv_rank_pair(psl.pv.pvbatch.lightness TestPVBatchLightness.py lightness lightness)
    # screenshots beyond the view's size (ParaView renders them in tiles) equal a render of a
    # view of that size: 2x, 4x and 700x500; 3 ranks against the separate 1-rank run
    psl_pv_rank_pair(psl.pv.pvbatch.tiles TestPVBatchTiles.py tiles tiles)
    # a LIC surface at Opacity 0.4 blends as the Surface representation does (depth peeling on
    # and off, an opaque sphere inside it, a translucent box in front); 3 ranks against 1 no
    # worse than the Surface representation's own
    psl_pv_rank_pair(psl.pv.pvbatch.translucent TestPVBatchTranslucent.py translucent translucent)
    # the same image on every run and rank count (issue 29): every setting case on the teapot, a
    # sphere in pieces and the slice, Distributed and Replicated, once at 1 rank and twice at 3
    # (the second against the first and the 1-rank run): 100% within 1/255
    set(psl_det "${psl_test_output}/pv_determinism")
    psl_pv_test(psl.pv.pvbatch.determinism.np1 "${psl_det}_np1/determinism"
      "${PSL_PVBATCH}" "${psl_pv_dir}/TestPVBatchDeterminism.py" "${psl_plugin_file}"
      "${psl_det}_np1")
    psl_pv_test(psl.pv.pvbatch.determinism.np3a "${psl_det}_np3a/determinism"
      ${PSL_MPIEXEC_LAUNCH} ${MPIEXEC_NUMPROC_FLAG} 3 ${PSL_STAGGER} "${PSL_PVBATCH}" --symmetric
      "${psl_pv_dir}/TestPVBatchDeterminism.py" "${psl_plugin_file}" "${psl_det}_np3a"
      "${psl_det}_np1")
    psl_pv_test(psl.pv.pvbatch.determinism.np3b "${psl_det}_np3b/determinism"
      ${PSL_MPIEXEC_LAUNCH} ${MPIEXEC_NUMPROC_FLAG} 3 ${PSL_STAGGER} "${PSL_PVBATCH}" --symmetric
      "${psl_pv_dir}/TestPVBatchDeterminism.py" "${psl_plugin_file}" "${psl_det}_np3b"
      "${psl_det}_np3a" "${psl_det}_np1")
    set_tests_properties(psl.pv.pvbatch.determinism.np1 PROPERTIES
      FIXTURES_SETUP psl_det1 ENVIRONMENT "PSL_ATTEMPT_TIMEOUT=200")
    set_tests_properties(psl.pv.pvbatch.determinism.np3a PROPERTIES
      FIXTURES_SETUP psl_det3 FIXTURES_REQUIRED psl_det1 ENVIRONMENT "PSL_ATTEMPT_TIMEOUT=200")
    set_tests_properties(psl.pv.pvbatch.determinism.np3b PROPERTIES
      FIXTURES_REQUIRED "psl_det1;psl_det3" ENVIRONMENT "PSL_ATTEMPT_TIMEOUT=200")
    # ParaView's first-render deadlock kept away: with rank 1's X display test refused (a
    # test-only LD_PRELOAD shim), 2-rank runs through the tests' launcher (ParaView alone) and,
    # without the launcher's option, with our plugin loaded must render (Repro/refused_x.sh;
    # scripts/repro-paraview-hang shows the deadlock without either)
    add_library(psl_refuse_first_xopen MODULE Repro/refuse_first_xopen.c)
    target_link_libraries(psl_refuse_first_xopen PRIVATE ${CMAKE_DL_LIBS})
    foreach (psl_mode IN ITEMS launcher plugin)
      add_test(NAME psl.pv.${psl_mode}.refused_x.np2
        COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/Repro/refused_x.sh" ${psl_mode}
        "$<TARGET_FILE:psl_refuse_first_xopen>" "${PSL_PVBATCH}" "${psl_plugin_file}"
        "${psl_test_output}/${psl_mode}_refused_x" ${PSL_MPIEXEC_LAUNCH})
      set_tests_properties(psl.pv.${psl_mode}.refused_x.np2 PROPERTIES TIMEOUT 300)
    endforeach ()
    # a long session in short (scripts/soak --paraview runs 500 frames): property changes,
    # representation switches, hide/show, resizes and time steps at 2 ranks; every frame against
    # its state's first render, malloc's live bytes within 1% and the resident size within 5%
    # (two whole periods of the actions), file descriptors and GL objects unchanged
    set(psl_soak "${psl_test_output}/pv_soak_np2")
    psl_pv_test(psl.pv.pvbatch.soak.np2 "${psl_soak}/soak"
      ${PSL_MPIEXEC_LAUNCH} ${MPIEXEC_NUMPROC_FLAG} 2 ${PSL_STAGGER} "${PSL_PVBATCH}" --symmetric
      "${psl_pv_dir}/TestPVBatchSoak.py" "${psl_plugin_file}" "${psl_soak}"
      --frames 250 --warmup 50)
    set_tests_properties(psl.pv.pvbatch.soak.np2 PROPERTIES ENVIRONMENT "PSL_ATTEMPT_TIMEOUT=150")
    # at the built-in's settings ours looks like it (lightness mean and spread, saturation) on a
    # slice, a sphere and the OpenFOAM cavity, Blend and Multiply, EnhanceContrast Off and Color
    # Only; the noise's value range acts as the built-in's
    set(psl_look "${psl_test_output}/pv_look_np1")
    psl_pv_test(psl.pv.pvbatch.look.np1 "${psl_look}/look"
      "${PSL_PVBATCH}" "${psl_pv_dir}/TestPVBatchLook.py" "${psl_plugin_file}" "${psl_look}"
      "${PROJECT_SOURCE_DIR}/Data/OpenFOAM/cavity3d/cavity3d.foam")
    # a real simulation result through ParaView's OpenFOAM reader (3D lid-driven cavity): against
    # the Surface representation at 1 and 3 ranks, 3 ranks against the separate 1-rank run
    set(psl_foam_case "${PROJECT_SOURCE_DIR}/Data/OpenFOAM/cavity3d/cavity3d.foam")
    set(psl_foam1 "${psl_test_output}/pv_foam_np1")
    set(psl_foam3 "${psl_test_output}/pv_foam_np3")
    psl_pv_test(psl.pv.pvbatch.foam.np1 "${psl_foam1}/foam"
      "${PSL_PVBATCH}" "${psl_pv_dir}/TestPVBatchFoam.py" "${psl_plugin_file}" "${psl_foam1}"
      "${psl_foam_case}")
    set_tests_properties(psl.pv.pvbatch.foam.np1 PROPERTIES FIXTURES_SETUP psl_pv_foam1)
    psl_pv_test(psl.pv.pvbatch.foam.np3 "${psl_foam3}/foam"
      ${PSL_MPIEXEC_LAUNCH} ${MPIEXEC_NUMPROC_FLAG} 3 ${PSL_STAGGER} "${PSL_PVBATCH}" --symmetric
      "${psl_pv_dir}/TestPVBatchFoam.py" "${psl_plugin_file}" "${psl_foam3}" "${psl_foam_case}"
      "${psl_foam1}/foam_lic.png")
    set_tests_properties(psl.pv.pvbatch.foam.np3 PROPERTIES FIXTURES_REQUIRED psl_pv_foam1)
    # the animated LIC through SaveAnimation: a seamless loop, frames that differ; 3 ranks
    # against the separate 1-rank run's frames
    set(psl_anim1 "${psl_test_output}/pv_animated_np1")
    set(psl_anim3 "${psl_test_output}/pv_animated_np3")
    psl_pv_test(psl.pv.pvbatch.animated.np1 "${psl_anim1}/animated"
      "${PSL_PVBATCH}" --symmetric "${psl_pv_dir}/TestPVBatchAnimated.py" "${psl_plugin_file}"
      "${psl_anim1}")
    set_tests_properties(psl.pv.pvbatch.animated.np1 PROPERTIES FIXTURES_SETUP psl_pv_anim1)
    psl_pv_test(psl.pv.pvbatch.animated.np3 "${psl_anim3}/animated"
      ${PSL_MPIEXEC_LAUNCH} ${MPIEXEC_NUMPROC_FLAG} 3 ${PSL_STAGGER} "${PSL_PVBATCH}" --symmetric
      "${psl_pv_dir}/TestPVBatchAnimated.py" "${psl_plugin_file}" "${psl_anim3}" --reference
      "${psl_anim1}")
    set_tests_properties(psl.pv.pvbatch.animated.np3 PROPERTIES FIXTURES_REQUIRED psl_pv_anim1)
    # the progressive LIC of interactive renders: within 0.35 of a still frame's time at 1 and 2
    # ranks (timed: run alone), the still frame after the interaction as a fresh one
    foreach (np IN ITEMS 1 2)
      set(psl_inter "${psl_test_output}/pv_interactive_np${np}")
      psl_pv_launch(${np} psl_launch)
      psl_pv_test(psl.pv.pvbatch.interactive.np${np} "${psl_inter}/interactive"
        ${psl_launch} "${PSL_PVBATCH}" --symmetric "${psl_pv_dir}/TestPVBatchInteractive.py"
        "${psl_plugin_file}" "${psl_inter}")
      set_tests_properties(psl.pv.pvbatch.interactive.np${np} PROPERTIES RUN_SERIAL TRUE)
    endforeach ()
    # arrays on some ranks only: colouring by one, vectors on one (3 ranks)
    set(psl_part "${psl_test_output}/pv_partial_np3")
    psl_pv_test(psl.pv.pvbatch.np3.partial "${psl_part}/partial"
      ${PSL_MPIEXEC_LAUNCH} ${MPIEXEC_NUMPROC_FLAG} 3 ${PSL_STAGGER} "${PSL_PVBATCH}" --symmetric
      "${psl_pv_dir}/TestPVBatchPartial.py" "${psl_plugin_file}" "${psl_part}")
    # bad input never crashes or hangs the ranks: missing, cell-data and NaN/Inf vectors, absurd
    # parameters, a 7x3 view, an input empty on every rank
    set(psl_pvbad "${psl_test_output}/pv_lic_np3_badinput.png")
    psl_pv_test(psl.pv.pvbatch.np3.badinput "${psl_pvbad}"
      ${PSL_MPIEXEC_LAUNCH} ${MPIEXEC_NUMPROC_FLAG} 3 ${PSL_STAGGER} "${PSL_PVBATCH}"
      --symmetric "${psl_pv_dir}/TestPVBatchBadInput.py" "${psl_plugin_file}" "${psl_pvbad}")
    # the seed's scene: a surface inside a 3D vector volume, through Resample With Dataset
    set(psl_pvv "${psl_test_output}/pv_lic_np3_volume.png")
    psl_pv_test(psl.pv.pvbatch.np3.volume "${psl_pvv}"
      ${PSL_MPIEXEC_LAUNCH} ${MPIEXEC_NUMPROC_FLAG} 3 ${PSL_STAGGER} "${PSL_PVBATCH}"
      --symmetric "${psl_pv_dir}/TestPVBatchLIC.py" "${psl_plugin_file}" "${psl_pvv}"
      --volume --self-reference)
  endif ()
endif ()
# ---- in situ (ParaView Catalyst): a C++ MPI mini-simulation with a Catalyst adaptor, and
# ParaView's own Python miniapp, both with our representation in a Catalyst script ----
foreach (psl_insitu IN ITEMS insitu miniapp)
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/InSitu/${psl_insitu}.cmake")
    include("${CMAKE_CURRENT_SOURCE_DIR}/InSitu/${psl_insitu}.cmake")
  endif ()
endforeach ()
# installing for users: `cmake --install` into a fresh prefix, then pvbatch finds the plugin
# without LoadPlugin through PV_PLUGIN_PATH and through PV_PLUGIN_CONFIG_FILE
if (PSL_PVBATCH)
  add_test(NAME psl.install
    COMMAND sh "${psl_pv_dir}/install_test.sh" "${CMAKE_COMMAND}" "${CMAKE_BINARY_DIR}"
            "${PSL_PVBATCH}" "${psl_test_output}/install")
  set_tests_properties(psl.install PROPERTIES TIMEOUT 300)
endif ()
# the pass from Python (the parallelsurfacelic package of the build tree) and from a C++ program
# outside the tree (find_package(ParallelSurfaceLIC) against an installed prefix, which also runs
# the Python example from that prefix): the C++ image test's "slice" scene against its baseline
if (PSL_PVPYTHON AND TARGET ParallelSurfaceLIC::Python)
  add_test(NAME psl.python.example
    COMMAND ${PSL_X_RETRY} "${PSL_PVPYTHON}" "${psl_pv_dir}/example_lic_pass.py"
            "${psl_test_output}/python_example.png"
            --baseline "${psl_baselines}/TestSurfaceLIC_slice.png")
  set_tests_properties(psl.python.example PROPERTIES TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${psl_python_dir}")
  add_test(NAME psl.install.package
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/Package/package_test.sh" "${CMAKE_COMMAND}"
            "${CMAKE_BINARY_DIR}" "${PSL_PVPYTHON}" "${psl_test_output}/package"
            "${psl_baselines}/TestSurfaceLIC_slice.png")
  set_tests_properties(psl.install.package PROPERTIES TIMEOUT 400)
endif ()
if (PSL_MPIEXEC AND PSL_PVSERVER AND PSL_PVPYTHON)
  set(psl_cs "${psl_test_output}/pv_lic_clientserver.png")
  add_test(NAME psl.pv.clientserver
    COMMAND sh "${psl_pv_dir}/run_client_server.sh" "${PSL_MPIEXEC}" "${PSL_PVSERVER}"
            "${PSL_PVPYTHON}" "${psl_plugin_file}" "${psl_cs}"
            "${psl_baselines}/pv_lic_teapot_np1.png")
  set_tests_properties(psl.pv.clientserver PROPERTIES TIMEOUT 300)
endif ()
if (PSL_PARAVIEW)
  set(psl_gui_lic "${psl_test_output}/pv_lic_gui.png")
  psl_pv_test(psl.pv.gui "${psl_gui_lic}"
    "${PSL_PARAVIEW}" "--script=${psl_pv_dir}/TestGUILIC.py" --exit)
  set_tests_properties(psl.pv.gui PROPERTIES
    ENVIRONMENT "PSL_PLUGIN=${psl_plugin_file};PSL_OUTPUT=${psl_gui_lic};PSL_TEST_DIR=${psl_pv_dir};PSL_BASELINE=${psl_baselines}/pv_lic_teapot_np1.png")
  # the Properties panel: our groups' widgets visible with Parallel Surface LIC, hidden with
  # Surface (ParaView's test player), and a screenshot of the panel (openbox, xdotool, xwd)
  add_test(NAME psl.pv.gui.panel
    COMMAND sh "${psl_pv_dir}/gui_panel.sh" "${PSL_PARAVIEW}" "${psl_plugin_file}" "${psl_pv_dir}"
            "${psl_test_output}/gui_panel")
  set_tests_properties(psl.pv.gui.panel PROPERTIES TIMEOUT 400 RESOURCE_LOCK psl_gui_desktop)
  if (PSL_MPIEXEC AND PSL_PVSERVER)
    # a camera drag in the GUI client against a 2-rank pvserver with the progressive LIC, done
    # twice (plain surface, then progressive): no stale stripe in any frame (xdotool, xwd)
    add_test(NAME psl.pv.gui.drag
      COMMAND sh "${psl_pv_dir}/gui_drag.sh" "${PSL_MPIEXEC}" "${PSL_PVSERVER}" "${PSL_PARAVIEW}"
              "${psl_plugin_file}" "${psl_pv_dir}" "${psl_test_output}/gui_drag")
    set_tests_properties(psl.pv.gui.drag PROPERTIES TIMEOUT 400 RESOURCE_LOCK psl_gui_desktop)
  endif ()
endif ()

# ---- libFuzzer target for the tile decoder (clang only, off by default) ----
option(PSL_BUILD_FUZZERS "Build libFuzzer targets (clang)" OFF)
if (PSL_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_tile_decoder Fuzz/fuzz_tile_decoder.cxx
    "${PROJECT_SOURCE_DIR}/RenderPasses/Core/psl_tile_codec.cxx")
  target_include_directories(fuzz_tile_decoder PRIVATE "${PROJECT_SOURCE_DIR}/RenderPasses/Core")
  target_link_libraries(fuzz_tile_decoder PRIVATE "${PSL_LZ4_LIBRARY}" ZLIB::ZLIB)
  # -fno-sanitize-recover: a UBSan report aborts, so that libFuzzer stops and saves the input
  # (otherwise UBSan only prints and fuzzing goes on); the same flags as scripts/fuzz.
  target_compile_options(fuzz_tile_decoder PRIVATE -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=undefined)
  target_link_options(fuzz_tile_decoder PRIVATE -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=undefined)
endif ()

# Labels and processor counts, as VTK's test helpers set them: `ctest -L unit` (no display),
# `-L gpu` (one process, a display), `-L mpi` (several ranks), `-L paraview` (pvbatch, pvserver,
# the GUI); PROCESSORS is the rank count, so that `ctest -j N` does not oversubscribe the cores.
get_property(psl_tests DIRECTORY PROPERTY TESTS)
foreach (psl_test IN LISTS psl_tests)
  if (psl_test MATCHES "^psl\\.(unit|plugin\\.generated|compositer\\.dummy)$")
    set(psl_label unit)
  elseif (psl_test MATCHES "^psl\\.(pv|plugin|install|python)")
    set(psl_label paraview)
  elseif (psl_test MATCHES "^psl\\.(mpi|compositer)\\.")
    set(psl_label mpi)
  else ()
    set(psl_label gpu)
  endif ()
  set_tests_properties(${psl_test} PROPERTIES LABELS "ParallelSurfaceLIC;${psl_label}")
  if (psl_test MATCHES "np([0-9]+)")
    set_tests_properties(${psl_test} PROPERTIES PROCESSORS ${CMAKE_MATCH_1})
  endif ()
endforeach ()
