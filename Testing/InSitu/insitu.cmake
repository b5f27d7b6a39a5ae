# ---- in situ: a C++ MPI mini-simulation with a legacy Catalyst adaptor (issue 30) ----
# Included by Testing/CMakeLists.txt (its scope: psl_plugin_file, PSL_PVBATCH, PSL_MPIEXEC_LAUNCH,
# PSL_STAGGER, psl_test_output, psl_pv_test). psl_insitu_sim advances a temperature in an unsteady
# flow on a grid split over its ranks (halo exchange by MPI_Sendrecv) and hands each rank's piece
# to vtkCPProcessor every step; catalyst_sim_lic.py (a v2 Catalyst script) slices the grid, shows
# the slice with "Parallel Surface LIC" coloured by the temperature and writes a PNG per step
# through a PNG extractor. The tests check the images (1 rank against 2 ranks) and the bad input
# (psl_insitu_check.py).
if (NOT TARGET ParaView::PythonCatalyst OR NOT TARGET ParaView::Catalyst OR NOT TARGET MPI::MPI_C)
  message(STATUS "in situ example: ParaView's Catalyst or MPI not found; not built")
  return ()
endif ()

set(psl_insitu_dir "${CMAKE_CURRENT_LIST_DIR}")
add_executable(psl_insitu_sim
  "${psl_insitu_dir}/psl_insitu_sim.cxx"
  "${psl_insitu_dir}/psl_insitu_adaptor.cxx")
target_link_libraries(psl_insitu_sim PRIVATE
  ParaView::Catalyst ParaView::PythonCatalyst ParaView::RemotingCore VTK::ParallelMPI
  VTK::CommonDataModel MPI::MPI_C)
set_target_properties(psl_insitu_sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

if (NOT PSL_MPIEXEC OR NOT PSL_PVPYTHON)
  return ()
endif ()
# A small run: 64 x 8 x 32 points, 6 steps of 400 x 300 images; the checks run with pvpython
# (numpy and Testing/Python/psl_image_compare.py). Every run gets its own output folder; each
# test's verdict is OUT.ok, written by the check only if it holds.
set(psl_insitu_script "${psl_insitu_dir}/catalyst_sim_lic.py")
set(psl_insitu_check "${PSL_PVPYTHON}" "${psl_insitu_dir}/psl_insitu_check.py")
# (--disable-xdisplay-test: see Testing/Python/stagger.sh)
set(psl_insitu_run --grid 64 8 32 --steps 6 --substeps 4 --script "${psl_insitu_script}"
  --disable-xdisplay-test)
set(psl_insitu_env "PSL_PLUGIN=${psl_plugin_file}" "LP_NUM_THREADS=2")
# psl_insitu_test(NAME NP OUTDIR CHECK-ARGS... [SIM sim args...] [ENV VAR=VALUE...])
function (psl_insitu_test name np out)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "" "SIM;ENV")
  if (np EQUAL 1)
    set(launch)
  else ()
    set(launch ${PSL_MPIEXEC_LAUNCH} ${MPIEXEC_NUMPROC_FLAG} ${np} ${PSL_STAGGER})
  endif ()
  psl_pv_test(${name} "${out}"
    sh "${psl_insitu_dir}/psl_insitu_run.sh" "${out}"
    ${launch} $<TARGET_FILE:psl_insitu_sim> ${psl_insitu_run} --output "${out}" ${arg_SIM}
    -- ${psl_insitu_check} "${out}" --ranks ${np} ${arg_UNPARSED_ARGUMENTS})
  set_tests_properties(${name} PROPERTIES TIMEOUT 180 LABELS paraview
    ENVIRONMENT "${psl_insitu_env};${arg_ENV}")
endfunction ()

set(psl_insitu_out "${psl_test_output}/insitu")
psl_insitu_test(psl.pv.insitu.np1 1 "${psl_insitu_out}/np1" --steps 6)
set_tests_properties(psl.pv.insitu.np1 PROPERTIES FIXTURES_SETUP psl_insitu_np1)
psl_insitu_test(psl.pv.insitu.np2 2 "${psl_insitu_out}/np2" --steps 6
  --reference "${psl_insitu_out}/np1")
set_tests_properties(psl.pv.insitu.np2 PROPERTIES FIXTURES_REQUIRED psl_insitu_np1)
# (4 ranks on this machine's 2 cores: oversubscribed, slower, the same check)
psl_insitu_test(psl.pv.insitu.np4 4 "${psl_insitu_out}/np4" --steps 6
  --reference "${psl_insitu_out}/np1")
set_tests_properties(psl.pv.insitu.np4 PROPERTIES FIXTURES_REQUIRED psl_insitu_np1)
# bad input: (a) the script asks for vectors the simulation does not give, (b) step 2 empty on
# rank 1, (c) step 2 without "velocity" on every rank; each on 2 ranks
psl_insitu_test(psl.pv.insitu.missing_array 2 "${psl_insitu_out}/missing_array" --steps 6
  --no-lic-steps all --warned-steps all ENV "PSL_INSITU_VECTORS=no_such_vectors")
psl_insitu_test(psl.pv.insitu.empty_ranks 2 "${psl_insitu_out}/empty_ranks" --steps 6
  --empty-step 2 --reference "${psl_insitu_out}/np1" SIM --empty-step 2 --empty-ranks 1)
set_tests_properties(psl.pv.insitu.empty_ranks PROPERTIES FIXTURES_REQUIRED psl_insitu_np1)
psl_insitu_test(psl.pv.insitu.no_vectors 2 "${psl_insitu_out}/no_vectors" --steps 6
  --no-lic-steps 2 --warned-steps 2 --reference "${psl_insitu_out}/np1" SIM --no-vectors-step 2)
set_tests_properties(psl.pv.insitu.no_vectors PROPERTIES FIXTURES_REQUIRED psl_insitu_np1)
# the animated LIC through Catalyst: its phase the simulation time / PSL_INSITU_ANIMATION_PERIOD
psl_insitu_test(psl.pv.insitu.animated 1 "${psl_insitu_out}/animated" --steps 6 --period 0.5
  ENV "PSL_INSITU_ANIMATE=1" "PSL_INSITU_ANIMATION_PERIOD=0.5")
