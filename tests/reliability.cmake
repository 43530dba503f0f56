# Reliability (issue 13): more refusals of bad inputs and faults, with the
# helpers of CMakeLists.txt (femxdem_hostile, expect_failure, hostile_dir).

# Identical inputs give bitwise identical outputs, into a fresh and into a
# used output directory, on 2 threads.
add_test(NAME coupling.determinism
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reliability/check_determinism.sh $<TARGET_FILE:femxdem-bvp>
                 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/two_cells.prm ${FEMXDEM_COUPLING_DIR}/sample_150.h5
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/compare_gauss_points.py ${FEMXDEM_PYTHON}
         WORKING_DIRECTORY ${FEMXDEM_COUPLING_DIR})
set_tests_properties(coupling.determinism PROPERTIES FIXTURES_REQUIRED dem_sample
                     LABELS "coupling;hostile" PROCESSORS 2
                     PASS_REGULAR_EXPRESSION IDENTICAL_INPUTS_IDENTICAL_OUTPUTS)

# The same for the shipped cube case (the issue's 277 / 275 iterations).
add_test(NAME coupling.determinism_cube
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reliability/check_determinism.sh $<TARGET_FILE:femxdem-bvp>
                 ${PROJECT_SOURCE_DIR}/apps/bvp/cases/cube_element/ctt.prm ${FEMXDEM_COUPLING_DIR}/sample_150.h5
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/compare_gauss_points.py ${FEMXDEM_PYTHON} shipped
         WORKING_DIRECTORY ${FEMXDEM_COUPLING_DIR})
set_tests_properties(coupling.determinism_cube PROPERTIES FIXTURES_REQUIRED dem_sample
                     LABELS "coupling;hostile" PROCESSORS 2
                     PASS_REGULAR_EXPRESSION IDENTICAL_INPUTS_IDENTICAL_OUTPUTS)

# Too few particles for a periodic RVE: refused at once, the count named.
set(reliability_dir ${CMAKE_CURRENT_SOURCE_DIR}/reliability)
femxdem_hostile(rve.too_few_particles "15 particles are too few for a periodic RVE.*use more than [12][0-9] particles"
                ${rve} ${reliability_dir}/rve_too_few_particles.prm)
femxdem_hostile(rve.too_few_particles_late "periodic cell too small: .* of 20 particles: the cell holds too few particles for this deformation \\(use more\\)"
                ${rve} ${reliability_dir}/rve_too_few_particles_late.prm)

# A time-independent load that fails the first step: no cut can help, so the
# run stops after one try at the Minimum step, naming the load.
femxdem_hostile(bvp.constant_load_fails_first_step
                "one try at the Minimum step.*first load step failed down to the Minimum step.*The loads Pressures '1: 1e12' do not depend on time"
                ${bvp} ${reliability_dir}/constant_load.prm)

# Each eq-27/28 parameter at its placeholder default is named in a warning
# (compared as a number); fitted ones not.
add_test(NAME app.bvp.placeholder_law_warning
         COMMAND bash ${reliability_dir}/check_placeholder_warning.sh $<TARGET_FILE:femxdem-bvp>
                 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/two_cells.prm ${FEMXDEM_COUPLING_DIR}/sample_150.h5
         WORKING_DIRECTORY ${FEMXDEM_COUPLING_DIR})
set_tests_properties(app.bvp.placeholder_law_warning PROPERTIES
                     FIXTURES_REQUIRED dem_sample LABELS "app;coupling;hostile"
                     PASS_REGULAR_EXPRESSION PLACEHOLDER_WARNING_OK)

# An unknown option anywhere is named; femxdem-rve-analyze has --version.
femxdem_hostile(rve.unknown_option_after_file "unknown option '--bogus'"
                ${rve} ${reliability_dir}/rve_too_few_particles.prm --bogus)
add_test(NAME app.rve_analyze.version
         COMMAND bash -c "$0 --version && echo VERSION_EXIT_0" $<TARGET_FILE:femxdem-rve-analyze>)
set_tests_properties(app.rve_analyze.version PROPERTIES LABELS app
                     PASS_REGULAR_EXPRESSION "femxdem-rve-analyze \\(femxdem\\) revision .*build type.*VERSION_EXIT_0")

# femxdem_bvp_dem_time_step(<name> <Time step> <pass regex> [debug]): the
# two-cell FEM x DEM case with a fixed DEM Time step must be refused at model
# creation (bvp_dem_refusal.sh); without "debug" the message must carry no
# developer location, with it (FEMXDEM_DEBUG=1) it must.
function(femxdem_bvp_dem_time_step name time_step pass)
  set(fail "NOT_A_REFUSAL;DEVELOPER_LOCATION")
  if(ARGN STREQUAL "debug")
    set(fail "NOT_A_REFUSAL;NO_DEVELOPER_LOCATION")
  endif()
  add_test(NAME hostile.bvp.${name}
           COMMAND bash ${reliability_dir}/bvp_dem_refusal.sh $<TARGET_FILE:femxdem-bvp>
                   ${CMAKE_CURRENT_SOURCE_DIR}/coupling/two_cells.prm ${FEMXDEM_COUPLING_DIR}/sample_150.h5
                   "s|    set Tangent = sample moduli|    set Tangent = sample moduli\\n    subsection Numerics\\n      set Time step = ${time_step}\\n    end|"
                   ${ARGN}
           WORKING_DIRECTORY ${FEMXDEM_COUPLING_DIR})
  set_tests_properties(hostile.bvp.${name} PROPERTIES
                       FIXTURES_REQUIRED dem_sample LABELS "hostile;app"
                       PASS_REGULAR_EXPRESSION "${pass}"
                       FAIL_REGULAR_EXPRESSION "${fail}")
endfunction()
# A DEM time step above the critical one, and a million times below it (the
# issue's 1e-300 s), inside femxdem-bvp: refused, naming both time steps.
femxdem_bvp_dem_time_step(dem_time_step_large 1e-3
  "Time step = 0.001 s is above the critical time step.*REFUSED_CLEANLY")
femxdem_bvp_dem_time_step(dem_time_step_tiny 1e-300
  "Time step = 1e-300 s is below 1e-6 of the critical time step.*REFUSED_CLEANLY")
# The same with FEMXDEM_DEBUG=1: the message ends in the developers'
# location of the dem::Error.
femxdem_bvp_dem_time_step(dem_error_location_in_debug 1e-3
  "Time step = 0.001 s is above the critical time step.*\\.cc:[0-9]+\\].*REFUSED_CLEANLY" debug)

# Refusal tests defined elsewhere that belong to the hostile set too.
set_property(TEST coupling.restart app.bvp.minimum_step_checkpoint
             APPEND PROPERTY LABELS hostile)

# A UTF-8 byte-order mark is accepted by femxdem-rve too: the .prm is parsed
# (its first entry read) and the run reaches its own refusal of 15 particles.
add_test(NAME hostile.rve.byte_order_mark
         COMMAND bash -c "printf '\\xEF\\xBB\\xBF' > bom_rve.prm && cat $1 >> bom_rve.prm && $0 bom_rve.prm; echo EXIT_CODE_$?" ${rve} ${reliability_dir}/rve_too_few_particles.prm
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/hostile_work)
set_tests_properties(hostile.rve.byte_order_mark PROPERTIES LABELS "hostile;app"
                     PASS_REGULAR_EXPRESSION "15 particles are too few.*EXIT_CODE_1")

# femxdem-rve's output policy: an earlier series.tsv is moved aside.
add_test(NAME hostile.rve.old_series_moved_aside
         COMMAND bash ${reliability_dir}/check_rve_old_series.sh ${rve} ${reliability_dir}/rve_too_few_particles.prm
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/hostile_work)
set_tests_properties(hostile.rve.old_series_moved_aside PROPERTIES LABELS "hostile;app"
                     PASS_REGULAR_EXPRESSION OLD_SERIES_MOVED_ASIDE)

# A pressure on a face whose normal displacement is prescribed.
femxdem_hostile(bvp.pressure_on_normal_fixed_face
                "Pressures: '5: 2e4': boundary id 5 is normal to z, and Dirichlet boundaries prescribe its displacement along z"
                ${bvp} ${reliability_dir}/pressure_on_normal_fixed_face.prm)

# Paths in a .prm start at its folder; --output at the working directory.
add_test(NAME hostile.paths.relative_to_prm
         COMMAND bash ${reliability_dir}/check_relative_paths.sh $<TARGET_FILE:femxdem-rve>
                 $<TARGET_FILE:femxdem-bvp> ${CMAKE_CURRENT_SOURCE_DIR}/apps/hostile/valid.prm
                 ${FEMXDEM_COUPLING_DIR}/sample_150.h5 ${PROJECT_SOURCE_DIR}/apps/bvp/samples/sample_150.prm)
set_tests_properties(hostile.paths.relative_to_prm PROPERTIES LABELS "hostile;app"
                     FIXTURES_REQUIRED dem_sample PASS_REGULAR_EXPRESSION RELATIVE_PATHS_OK)

# A sample records its Density scaling; a run with another one says so.
add_test(NAME hostile.bvp.density_scaling_note
         COMMAND bash ${reliability_dir}/check_density_scaling_note.sh $<TARGET_FILE:femxdem-bvp>
                 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/two_cells.prm ${FEMXDEM_COUPLING_DIR}/sample_150.h5
         WORKING_DIRECTORY ${FEMXDEM_COUPLING_DIR})
set_tests_properties(hostile.bvp.density_scaling_note PROPERTIES LABELS "hostile;app"
                     FIXTURES_REQUIRED dem_sample PASS_REGULAR_EXPRESSION DENSITY_SCALING_NOTE_OK)

# femxdem-rve on a full disk (Save sample, the series): refused naming the
# file and the reason, nothing partial left behind.
add_test(NAME hostile.rve.full_disk
         COMMAND bash ${reliability_dir}/check_rve_full_disk.sh $<TARGET_FILE:femxdem-rve>
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_failure.sh
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(hostile.rve.full_disk PROPERTIES LABELS "hostile;app"
                     PASS_REGULAR_EXPRESSION FULL_DISK_REFUSED_CLEANLY)
# femxdem-bvp on a full disk (a small tmpfs; skipped where mount is not
# allowed): the VTU output and a checkpoint, named in one line, nothing
# partial left behind.
add_test(NAME hostile.bvp.full_disk
         COMMAND bash ${reliability_dir}/check_bvp_full_disk.sh $<TARGET_FILE:femxdem-bvp>
                 ${hostile_dir}/valid.prm ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_failure.sh
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(hostile.bvp.full_disk PROPERTIES LABELS "hostile;app" SKIP_RETURN_CODE 77
                     PASS_REGULAR_EXPRESSION BVP_FULL_DISK_REFUSED_CLEANLY)

# A fresh run into a longer earlier run's directory leaves none of its RVE
# snapshots behind.
add_test(NAME hostile.bvp.fresh_run_rve_snapshots
         COMMAND bash ${reliability_dir}/check_rve_snapshots_fresh_run.sh $<TARGET_FILE:femxdem-bvp>
                 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/two_cells.prm ${FEMXDEM_COUPLING_DIR}/sample_150.h5
         WORKING_DIRECTORY ${FEMXDEM_COUPLING_DIR})
set_tests_properties(hostile.bvp.fresh_run_rve_snapshots PROPERTIES
                     FIXTURES_REQUIRED dem_sample LABELS "hostile;app;coupling"
                     PASS_REGULAR_EXPRESSION FRESH_RUN_SNAPSHOTS_OK)

# femxdem-rve's unload-reload entries are read (they were ignored).
add_test(NAME app.rve.unload_reload
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_rve_unload_reload.sh $<TARGET_FILE:femxdem-rve>
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(app.rve.unload_reload PROPERTIES LABELS app PASS_REGULAR_EXPRESSION UNLOAD_RELOAD_OK)
