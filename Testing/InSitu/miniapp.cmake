# ParaView's own Python miniapp (paraview.demos.wavelet_miniapp: a distributed Wavelet, RTData
# changing with the step) with the Catalyst v2 script catalyst_wavelet_lic.py: the domain
# boundary with Calculator vectors, "Parallel Surface LIC" coloured by RTData, a PNG per step
# from PNG extractors (and the same view with the Surface representation, the reference).
# Included by Testing/CMakeLists.txt (its psl_pv_test(), PSL_* launchers, psl_plugin_file).
#   .np1       1 rank: a PNG per step, the LIC there (streaks; against the Surface images)
#   .np3       3 ranks (--symmetric): the same, and each step's PNG within 1/255 of .np1's
#              (the surface has no point normals: the LIC's projection takes each triangle's
#              own, so a crease on a pieces' seam is the same on any number of ranks)
#   .badarray  3 ranks, the LIC's vectors a name the data lacks: a warning on every rank, every
#              step drawn without LIC, the miniapp runs to its last step and exits 0
# Each run goes through Testing/Python/retry_x_race.sh (only a lost X-display race is rerun; an
# attempt longer than PSL_ATTEMPT_TIMEOUT is a hang and fails) and miniapp_run.sh (the miniapp,
# then miniapp_check.py with pvpython; the verdict OUTDIR/miniapp.ok).
if (PSL_PVBATCH AND PSL_PVPYTHON)
  set(psl_miniapp_dir "${CMAKE_CURRENT_LIST_DIR}")
  set(psl_miniapp_steps 4)
  # 41^3 points (the miniapp's default 101^3 is 25 times as many): a few seconds a step at 3 ranks
  set(psl_miniapp_args -m paraview.demos.wavelet_miniapp
    --script "${psl_miniapp_dir}/catalyst_wavelet_lic.py" --script-version 2 --channel input
    -t ${psl_miniapp_steps} --size 41)
  # psl_miniapp_test(NAME TAG NP CHECK_ARGS...): the miniapp on NP ranks into OUTDIR pv_catalyst_TAG
  function (psl_miniapp_test name tag np)
    set(out "${psl_test_output}/pv_catalyst_${tag}")
    psl_pv_launch(${np} launch)
    set(symmetric)
    if (np GREATER 1)
      set(symmetric --symmetric)
    endif ()
    psl_pv_test(${name} "${out}/miniapp"
      bash "${psl_miniapp_dir}/miniapp_run.sh" "${out}" "${PSL_PVPYTHON}"
      ${launch} "${PSL_PVBATCH}" ${symmetric} ${psl_miniapp_args}
      -- --steps ${psl_miniapp_steps} --ranks ${np} ${ARGN})
    # (one attempt takes about 5 s at 1 rank, 10 to 25 s at 3 on the 2-core test machine)
    set_tests_properties(${name} PROPERTIES TIMEOUT 150 PROCESSORS ${np}
      ENVIRONMENT "PSL_PLUGIN=${psl_plugin_file};PSL_ATTEMPT_TIMEOUT=75")
  endfunction ()
  psl_miniapp_test(psl.pv.catalyst.miniapp.np1 miniapp_np1 1)
  set_tests_properties(psl.pv.catalyst.miniapp.np1 PROPERTIES
    FIXTURES_SETUP psl_catalyst_miniapp_np1)
  if (PSL_MPIEXEC)
    psl_miniapp_test(psl.pv.catalyst.miniapp.np3 miniapp_np3 3
      --reference "${psl_test_output}/pv_catalyst_miniapp_np1")
    set_tests_properties(psl.pv.catalyst.miniapp.np3 PROPERTIES
      FIXTURES_REQUIRED psl_catalyst_miniapp_np1)
    psl_miniapp_test(psl.pv.catalyst.miniapp.badarray miniapp_badarray 3
      --bad-array NoSuchVectors)
    set_tests_properties(psl.pv.catalyst.miniapp.badarray PROPERTIES
      ENVIRONMENT "PSL_PLUGIN=${psl_plugin_file};PSL_ATTEMPT_TIMEOUT=75;PSL_VECTORS=NoSuchVectors")
  endif ()
endif ()
