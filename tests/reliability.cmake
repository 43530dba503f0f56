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
