find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the DEM engine (label dem) and of whole RVE runs (label rve).
function(femxdem_add_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE femxdem_dem GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${FEMXDEM_WARNINGS})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

femxdem_add_gtest(contact_law_test dem dem/contact_law_test.cc)
femxdem_add_gtest(hertz_mindlin_test dem dem/hertz_mindlin_test.cc)
femxdem_add_gtest(neighbor_search_test dem dem/neighbor_search_test.cc)
femxdem_add_gtest(rve_test rve dem/rve_test.cc)
# Two of its tests belong to issue 14's stability checks as well: run them
# again under the label stability (ctest -L stability then covers them).
add_test(NAME stability.large_strain_and_blow_up
         COMMAND rve_test --gtest_filter=PeriodicRve.LargeStrainLosesNoContact:PeriodicRve.BlowUpStopsWithAnError)
set_tests_properties(stability.large_strain_and_blow_up PROPERTIES LABELS stability
                     PASS_REGULAR_EXPRESSION "\\[  PASSED  \\] 2 tests")
femxdem_add_gtest(allocation_test rve dem/allocation_test.cc)
femxdem_add_gtest(packing_text_test dem dem/packing_text_test.cc)
femxdem_add_gtest(rve_state_hdf5_test rve dem/rve_state_hdf5_test.cc)
femxdem_add_gtest(loading_test rve dem/loading_test.cc)
femxdem_add_gtest(degradation_fits_test dem dem/degradation_fits_test.cc)
femxdem_add_gtest(contact_network_test dem dem/contact_network_test.cc)
femxdem_add_gtest(write_atomically_test dem dem/write_atomically_test.cc)
femxdem_add_gtest(energy_balance_test stability dem/energy_balance_test.cc)
target_link_libraries(energy_balance_test PRIVATE femxdem_dem_io)
target_link_libraries(rve_state_hdf5_test PRIVATE femxdem_dem_io)

# Layering: dem/ must not include deal.II, fem/ or coupling/ headers;
# fem/ must not name DEM types.
add_test(NAME meta.layering
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/meta/check_layering.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(meta.layering PROPERTIES LABELS meta)
# The layering check itself, on fake trees with one violation each.
add_test(NAME meta.layering_detects
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/meta/check_layering_detects.sh ${CMAKE_CURRENT_SOURCE_DIR}/meta/check_layering.sh)
set_tests_properties(meta.layering_detects PROPERTIES LABELS meta)
# Every model tag the code cites is defined in docs/model.md (and the
# check catches a made-up one).
add_test(NAME meta.model_tags
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/meta/check_model_tags.sh ${PROJECT_SOURCE_DIR})
add_test(NAME meta.model_tags_detects
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/meta/check_model_tags.sh ${PROJECT_SOURCE_DIR} --self-test)
set_tests_properties(meta.model_tags meta.model_tags_detects PROPERTIES LABELS meta)
# The contact-law registry made from the laws' registration lines: a third
# law needs only its two files; bad lines are refused naming their file.
add_test(NAME meta.law_registry
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/meta/check_law_registry.sh
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER} ${CMAKE_COMMAND})
set_tests_properties(meta.law_registry PROPERTIES LABELS meta PASS_REGULAR_EXPRESSION LAW_REGISTRY_OK)
# ... and the engine built from a copy of dem/ with a made-up third law added
# as its two files only (meta/law_plugin/): registered everywhere, its
# kernel run on one, two and four lanes (about a minute: it compiles dem/).
add_test(NAME meta.law_plugin
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/meta/check_law_plugin.sh
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/law_plugin_work ${CMAKE_CXX_COMPILER}
                 ${CMAKE_COMMAND})
set_tests_properties(meta.law_plugin PROPERTIES LABELS meta PASS_REGULAR_EXPRESSION LAW_PLUGIN_OK TIMEOUT 900)
add_test(NAME meta.compare_series
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_compare_series.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/compare_series.py ${CMAKE_CURRENT_SOURCE_DIR}/apps/rve_demo.series)
set_tests_properties(meta.compare_series PROPERTIES LABELS meta)
add_test(NAME meta.series_io
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_series_io.py
                 ${CMAKE_CURRENT_BINARY_DIR}/series_io_work)
set_tests_properties(meta.series_io PROPERTIES LABELS meta)
# Skipped in FEMXDEM_NATIVE builds, where all code may use the host's AVX.
if(NOT FEMXDEM_NATIVE)
  add_test(NAME meta.avx_confined
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/meta/check_avx_confined.sh
                   $<TARGET_FILE:femxdem_dem>)
  set_tests_properties(meta.avx_confined PROPERTIES LABELS meta)
endif()

# App regression runs (label app).
add_test(NAME app.rve_demo.regression
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_rve_demo.sh
                 $<TARGET_FILE:femxdem-rve-demo> ${CMAKE_CURRENT_SOURCE_DIR}/apps/rve_demo.series)
# Bad input: the message names the key and value, and the exit code is non-zero.
set(expect_failure bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_failure.sh)
# What expect_failure.sh prints for an input that was not cleanly refused
# (success, a signal, an exit code other than 1): a test that matches fails.
set(refused_badly "EXIT_ZERO;NOT_A_REFUSAL")
add_test(NAME app.rve_demo.unknown_option
         COMMAND ${expect_failure} $<TARGET_FILE:femxdem-rve-demo> --particles 100 --bogus 1)
set_tests_properties(app.rve_demo.unknown_option PROPERTIES
                     PASS_REGULAR_EXPRESSION "unknown option '--bogus'" FAIL_REGULAR_EXPRESSION "${refused_badly}")
add_test(NAME app.rve_demo.bad_value
         COMMAND ${expect_failure} $<TARGET_FILE:femxdem-rve-demo> --particles abc)
set_tests_properties(app.rve_demo.bad_value PROPERTIES
                     PASS_REGULAR_EXPRESSION "option --particles: 'abc' is not a number"
                     FAIL_REGULAR_EXPRESSION "${refused_badly}")
# --help: the usage AND exit code 0 (the usage alone is also printed for bad
# arguments, with exit code 1).
add_test(NAME app.rve_demo.help COMMAND bash -c "$0 --help && echo HELP_EXIT_0" $<TARGET_FILE:femxdem-rve-demo>)
set_tests_properties(app.rve_demo.help PROPERTIES PASS_REGULAR_EXPRESSION "usage: femxdem-rve-demo.*HELP_EXIT_0")
set_tests_properties(app.rve_demo.regression app.rve_demo.unknown_option app.rve_demo.bad_value
                     app.rve_demo.help PROPERTIES LABELS app)

# femxdem-rve (RVE mode) regression and input checks (label app).
add_test(NAME app.rve.ctt_regression
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_rve_ctt.sh $<TARGET_FILE:femxdem-rve>
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/rve_ctt_small.prm
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/rve_ctt_small.series)
add_test(NAME app.rve.print_parameters
         COMMAND bash -c "rm -f all.prm && $0 --print-parameters all.prm && grep -q 'set Bond compressive strength' all.prm && grep -q 'subsection Element test' all.prm && echo PRINTED"
                 $<TARGET_FILE:femxdem-rve>
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(app.rve.print_parameters PROPERTIES PASS_REGULAR_EXPRESSION "PRINTED")
add_test(NAME app.rve.unknown_entry
         COMMAND ${expect_failure} $<TARGET_FILE:femxdem-rve> ${CMAKE_CURRENT_SOURCE_DIR}/apps/unknown_entry.prm)
set_tests_properties(app.rve.unknown_entry PROPERTIES
                     PASS_REGULAR_EXPRESSION "Number of particels" FAIL_REGULAR_EXPRESSION "${refused_badly}")
add_test(NAME app.rve.bad_value
         COMMAND ${expect_failure} $<TARGET_FILE:femxdem-rve> ${CMAKE_CURRENT_SOURCE_DIR}/apps/bad_value.prm)
set_tests_properties(app.rve.bad_value PROPERTIES
                     PASS_REGULAR_EXPRESSION "femxdem-rve: error: Line <2> of file.*Intermediate coefficient"
                     FAIL_REGULAR_EXPRESSION "${refused_badly};An error occurred in line")
add_test(NAME app.rve.missing_file
         COMMAND ${expect_failure} $<TARGET_FILE:femxdem-rve> no_such_file.prm)
set_tests_properties(app.rve.missing_file PROPERTIES
                     PASS_REGULAR_EXPRESSION "no_such_file.prm" FAIL_REGULAR_EXPRESSION "${refused_badly}")
add_test(NAME app.rve.bad_envelope
         COMMAND ${expect_failure} $<TARGET_FILE:femxdem-rve> --output ${CMAKE_CURRENT_BINARY_DIR}/bad_envelope_output
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/bad_envelope.prm)
set_tests_properties(app.rve.bad_envelope PROPERTIES
                     PASS_REGULAR_EXPRESSION "'Strength envelope': 'abc' is not a number"
                     FAIL_REGULAR_EXPRESSION "${refused_badly}" LABELS app)
# femxdem-rve --resume: stopped after a checkpoint and resumed (twice), a
# CTT with cycles and a TTT write the series of the uninterrupted run byte
# for byte; resume without a checkpoint or with other parameters refused.
add_test(NAME app.rve.resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_rve_resume.sh $<TARGET_FILE:femxdem-rve>
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/rve_ctt_small.prm)
set_tests_properties(app.rve.resume PROPERTIES PASS_REGULAR_EXPRESSION "RVE_RESUME_OK" LABELS rve)
# The Hertz-Mindlin law selected in the .prm: a CTT runs; bonds, energy
# tracking and an unknown law are refused (docs/model.md §1.10).
add_test(NAME app.rve.hertz_mindlin
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_rve_hertz_mindlin.sh $<TARGET_FILE:femxdem-rve>)
set_tests_properties(app.rve.hertz_mindlin PROPERTIES PASS_REGULAR_EXPRESSION "HERTZ_MINDLIN_OK" LABELS rve)
add_test(NAME app.rve.target_void_ratio
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_rve_target.sh $<TARGET_FILE:femxdem-rve>
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/rve_target_void_ratio.prm
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(app.rve.target_void_ratio PROPERTIES PASS_REGULAR_EXPRESSION "TARGET_REACHED"
                     LABELS app)
set_tests_properties(app.rve.ctt_regression app.rve.print_parameters app.rve.unknown_entry
                     app.rve.bad_value app.rve.missing_file PROPERTIES LABELS app)

# femxdem-rve-analyze on a synthetic campaign with known eq-27/eq-28 parameters.
add_test(NAME app.rve_analyze.synthetic
         COMMAND ${FEMXDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_rve_analyze.py
                 $<TARGET_FILE:femxdem-rve-analyze> ${CMAKE_CURRENT_BINARY_DIR}/rve_analyze_synthetic)
add_test(NAME app.rve_analyze.too_few_ctt
         COMMAND ${expect_failure} $<TARGET_FILE:femxdem-rve-analyze> --output x --ctt a.tsv)
set_tests_properties(app.rve_analyze.too_few_ctt PROPERTIES
                     PASS_REGULAR_EXPRESSION "at least 4 --ctt" FAIL_REGULAR_EXPRESSION "${refused_badly}")
set_tests_properties(app.rve_analyze.synthetic app.rve_analyze.too_few_ctt PROPERTIES LABELS app)

# scripts/localisation_map.py finds a synthetic band (label app).
add_test(NAME app.localisation_map
         COMMAND ${FEMXDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_localisation_map.py)
set_tests_properties(app.localisation_map PROPERTIES PASS_REGULAR_EXPRESSION "LOCALISATION_MAP_OK"
                     LABELS app)

# scripts/extra_ctt.py names its runs as the committed 40 % CTTs (all six
# found done) and refuses bad input (label app).
add_test(NAME app.extra_ctt
         COMMAND ${FEMXDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_extra_ctt.py)
set_tests_properties(app.extra_ctt PROPERTIES PASS_REGULAR_EXPRESSION "EXTRA_CTT_OK" LABELS app)

# benchmarks/time_vs_error/plot_pareto.py: its old form, --group-floors and
# --reference-peak on a synthetic grid, and its refusals (label app).
add_test(NAME app.plot_pareto
         COMMAND ${FEMXDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_plot_pareto.py)
set_tests_properties(app.plot_pareto PROPERTIES PASS_REGULAR_EXPRESSION "PLOT_PARETO_OK" LABELS app)

# scripts/critical_state_pairs.py on the committed 40 % runs of seed 1: the
# same critical state at 100 kPa (35 %), not at 200 kPa (25 %); a seed without
# runs is refused with nothing on standard output (label app).
add_test(NAME app.critical_state_pairs
         COMMAND bash -c "set -o pipefail; out=$(${FEMXDEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/critical_state_pairs.py) && echo \"$out\" | grep -q '^| 100 kPa .*| 35 %: yes (0.05, 0.003) |' && echo \"$out\" | grep -q '^| 200 kPa .*| 25 %: no (0.14, 0.034) |' && test $(echo \"$out\" | grep -c '^| [0-9]* kPa') = 5 && ! ${FEMXDEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/critical_state_pairs.py --seed 9 > pairs9.txt 2> /dev/null && test ! -s pairs9.txt && echo PAIRS_OK")
set_tests_properties(app.critical_state_pairs PROPERTIES PASS_REGULAR_EXPRESSION "PAIRS_OK" LABELS app)

# benchmarks/stability/band_profile.py measures a synthetic zone (label app).
add_test(NAME app.band_profile
         COMMAND ${FEMXDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_band_profile.py)
set_tests_properties(app.band_profile PROPERTIES PASS_REGULAR_EXPRESSION "BAND_PROFILE_OK"
                     LABELS app)
# benchmarks/time_vs_error/plot_convergence.py on the committed cube
# convergence rows: the Newton tolerance's first order (1.12 from 3e-2 to
# 1e-2), the load step's change from the default at the finer value, the
# floor; a case without rows is refused.
add_test(NAME app.plot_convergence
         COMMAND bash -c "set -o pipefail; out=$(${FEMXDEM_PYTHON} ${PROJECT_SOURCE_DIR}/benchmarks/time_vs_error/plot_convergence.py ${PROJECT_SOURCE_DIR}/benchmarks/time_vs_error/results_2026-12-18_cube_convergence.tsv --png conv.png) && echo \"$out\" | grep -q '^  0.01: curve 2.89%, peak 1.22%  order 1.12$' && echo \"$out\" | grep -q '^  0.025: curve 2.32%, peak 1.09%$' && echo \"$out\" | grep -q '^  1e-05: curve 1.47%' && echo \"$out\" | grep -q '^floor (curve against the default): 1.28% - 1.51%$' && test -s conv.png && ! ${FEMXDEM_PYTHON} ${PROJECT_SOURCE_DIR}/benchmarks/time_vs_error/plot_convergence.py ${PROJECT_SOURCE_DIR}/benchmarks/time_vs_error/results_2026-12-18_cube_convergence.tsv --case strip_small --png conv2.png 2> /dev/null && test ! -e conv2.png && echo CONVERGENCE_PLOT_OK")
set_tests_properties(app.plot_convergence PROPERTIES PASS_REGULAR_EXPRESSION "CONVERGENCE_PLOT_OK" LABELS app)
# benchmarks/stability/plot_mesh_study.py plots synthetic load tables.
add_test(NAME app.plot_mesh_study
         COMMAND ${FEMXDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_plot_mesh_study.py)
set_tests_properties(app.plot_mesh_study PROPERTIES PASS_REGULAR_EXPRESSION "PLOT_MESH_STUDY_OK"
                     LABELS app)

# The paper-claims checker reports every claim, 'not-run' when its inputs are missing.
add_test(NAME app.check_paper_claims.empty
         COMMAND bash -c "set -o pipefail && mkdir -p empty_campaign && ${FEMXDEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check_paper_claims.py empty_campaign > empty_campaign/claims.txt && test $(grep -c '^claim=' empty_campaign/claims.txt) -ge 50 && ! grep '^claim=' empty_campaign/claims.txt | grep -v 'verdict=not-run' && echo ALL_NOT_RUN"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# (The script's own exit code counts: it is no longer lost in a pipe.)
set_tests_properties(app.check_paper_claims.empty PROPERTIES PASS_REGULAR_EXPRESSION "ALL_NOT_RUN" LABELS app)
# Its holds/fails logic on synthetic campaigns (every run of
# scripts/paper_campaign.py for two seeds, analytic series): every claim
# holds on a baseline built to agree with the paper, and each of 37
# perturbations of one feature turns the claims it names to 'fails' (or
# 'not-run'); its exit code is checked directly (no pipe).
add_test(NAME app.check_paper_claims.synthetic
         COMMAND ${FEMXDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_paper_claims_synthetic.py
                 ${PROJECT_SOURCE_DIR}/scripts/check_paper_claims.py ${CMAKE_CURRENT_BINARY_DIR}/synthetic_campaign)
set_tests_properties(app.check_paper_claims.synthetic PROPERTIES
                     PASS_REGULAR_EXPRESSION "PAPER_CLAIMS_SYNTHETIC_OK" LABELS app)

# FEM core (label fem): deal.II tests with an MPI-aware GoogleTest main, run
# on 1 and on 2 ranks.
set(FEMXDEM_MPIEXEC ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe)
function(femxdem_add_fem_test name)
  add_executable(${name} ${ARGN} fem/fem_test_main.cc)
  target_link_libraries(${name} femxdem_fem GTest::gtest)
  deal_ii_setup_target(${name})
  foreach(ranks 1 2)
    set(dir ${CMAKE_CURRENT_BINARY_DIR}/${name}.np${ranks})
    file(MAKE_DIRECTORY ${dir})
    add_test(NAME fem.${name}.np${ranks}
             COMMAND ${FEMXDEM_MPIEXEC} -np ${ranks} $<TARGET_FILE:${name}>
             WORKING_DIRECTORY ${dir})
    set_tests_properties(fem.${name}.np${ranks} PROPERTIES LABELS fem PROCESSORS ${ranks})
  endforeach()
endfunction()
femxdem_add_fem_test(fem_material_test fem/material_test.cc fem/point_statistics_test.cc
                     fem/tsv_series_test.cc fem/parameter_table_test.cc)
femxdem_add_fem_test(fem_solver_test fem/solver_test.cc)
# CellAverages.UndefinedValuesAreLeftOut reads the VTU back (zlib blocks).
find_package(ZLIB REQUIRED)
target_link_libraries(fem_solver_test ZLIB::ZLIB)
femxdem_add_fem_test(fem_mesh_test fem/mesh_test.cc)
target_compile_definitions(fem_mesh_test PRIVATE FEMXDEM_MESH_DIR="${PROJECT_SOURCE_DIR}/meshes")

# femxdem-bvp (label app): rank/thread independence, input errors, help.
add_test(NAME app.bvp.ranks_and_threads
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_bvp_ranks.sh $<TARGET_FILE:femxdem-bvp>
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/bvp_ranks.prm
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/compare_tsv.py ${FEMXDEM_PYTHON}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(app.bvp.ranks_and_threads PROPERTIES PASS_REGULAR_EXPRESSION "RANKS_AND_THREADS_AGREE"
                     PROCESSORS 2)
add_test(NAME app.bvp.help COMMAND bash -c "$0 --help && echo HELP_EXIT_0" $<TARGET_FILE:femxdem-bvp>)
set_tests_properties(app.bvp.help PROPERTIES PASS_REGULAR_EXPRESSION "usage: femxdem-bvp.*HELP_EXIT_0")
add_test(NAME app.bvp.print_parameters
         COMMAND bash -c "rm -f bvp_all.prm && $0 --print-parameters bvp_all.prm && grep -q 'set Dirichlet boundaries' bvp_all.prm && grep -q 'subsection von Mises' bvp_all.prm && echo PRINTED"
                 $<TARGET_FILE:femxdem-bvp>
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(app.bvp.print_parameters PROPERTIES PASS_REGULAR_EXPRESSION "PRINTED")
add_test(NAME app.bvp.bad_dirichlet
         COMMAND ${expect_failure} $<TARGET_FILE:femxdem-bvp> --output ${CMAKE_CURRENT_BINARY_DIR}/bad_dirichlet_output
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/bvp_bad_dirichlet.prm)
set_tests_properties(app.bvp.bad_dirichlet PROPERTIES
                     PASS_REGULAR_EXPRESSION "Dirichlet boundaries.*5: zq" FAIL_REGULAR_EXPRESSION "${refused_badly}")
add_test(NAME app.bvp.bad_material
         COMMAND ${expect_failure} $<TARGET_FILE:femxdem-bvp> --output ${CMAKE_CURRENT_BINARY_DIR}/bad_material_output
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/bvp_unknown_material.prm)
set_tests_properties(app.bvp.bad_material PROPERTIES
                     PASS_REGULAR_EXPRESSION "Yield stress = -5" FAIL_REGULAR_EXPRESSION "${refused_badly}")
add_test(NAME app.bvp.missing_file
         COMMAND ${expect_failure} $<TARGET_FILE:femxdem-bvp> no_such_case.prm)
set_tests_properties(app.bvp.missing_file PROPERTIES
                     PASS_REGULAR_EXPRESSION "no_such_case.prm" FAIL_REGULAR_EXPRESSION "${refused_badly}")
set_tests_properties(app.bvp.ranks_and_threads app.bvp.help app.bvp.print_parameters
                     app.bvp.bad_dirichlet app.bvp.bad_material app.bvp.missing_file
                     PROPERTIES LABELS app)

# femxdem-rve: an unknown option and a --print-parameters without file are
# refused with the usage and a non-zero exit.
add_test(NAME app.rve.unknown_option COMMAND ${expect_failure} $<TARGET_FILE:femxdem-rve> --bogus)
set_tests_properties(app.rve.unknown_option PROPERTIES LABELS app
                     PASS_REGULAR_EXPRESSION "unknown option '--bogus'" FAIL_REGULAR_EXPRESSION "${refused_badly}")
# --print-parameters never overwrites a file (an input .prm given by slip):
# both apps refuse, name the file, exit non-zero and leave it unchanged.
add_test(NAME app.print_parameters_keeps_files
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_print_parameters_keeps_files.sh
                 $<TARGET_FILE:femxdem-rve> $<TARGET_FILE:femxdem-bvp>)
set_tests_properties(app.print_parameters_keeps_files PROPERTIES LABELS app PASS_REGULAR_EXPRESSION KEPT_OK)
add_test(NAME app.rve.print_parameters_needs_file COMMAND ${expect_failure} $<TARGET_FILE:femxdem-rve> --print-parameters)
set_tests_properties(app.rve.print_parameters_needs_file PROPERTIES LABELS app
                     PASS_REGULAR_EXPRESSION "usage: femxdem-rve" FAIL_REGULAR_EXPRESSION "${refused_badly}")

# A library of samples of several seeds (apps/bvp/samples/make_library.sh).
add_test(NAME app.sample_library
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_sample_library.sh $<TARGET_FILE:femxdem-rve>
                 ${PROJECT_SOURCE_DIR}/apps/bvp/samples/make_library.sh
                 ${PROJECT_SOURCE_DIR}/apps/bvp/samples/dense_II_150.prm)
set_tests_properties(app.sample_library PROPERTIES LABELS app PASS_REGULAR_EXPRESSION LIBRARY_OK)

# FEM x DEM coupling (label coupling). A fixture prepares the small sample.
set(FEMXDEM_COUPLING_DIR ${CMAKE_CURRENT_BINARY_DIR}/coupling_work)
file(MAKE_DIRECTORY ${FEMXDEM_COUPLING_DIR})
add_test(NAME coupling.make_sample
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coupling/make_sample.sh $<TARGET_FILE:femxdem-rve>
                 ${PROJECT_SOURCE_DIR}/apps/bvp/samples/sample_150.prm
         WORKING_DIRECTORY ${FEMXDEM_COUPLING_DIR})
set_tests_properties(coupling.make_sample PROPERTIES FIXTURES_SETUP dem_sample LABELS coupling
                     PASS_REGULAR_EXPRESSION SAMPLE_READY)
# The energy balance of an RVE-mode CTT (docs/energy_balance.md), on the
# sample the coupling.make_sample fixture prepares (a clean clone has none in
# apps/bvp/samples).
add_test(NAME app.rve.energy_balance
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_rve_energy.sh $<TARGET_FILE:femxdem-rve>
                 ${FEMXDEM_COUPLING_DIR}/sample_150.h5)
set_tests_properties(app.rve.energy_balance PROPERTIES LABELS "app;stability"
                     FIXTURES_REQUIRED dem_sample PASS_REGULAR_EXPRESSION ENERGY_BALANCED)
# The FEM side's and the DEM side's atomic writers keep one contract
# (fem/output_files.h, dem/io/write_atomically.h); label fem too, as the
# only test of fem/output_files.h's text writer.
add_executable(coupling_output_files_test coupling/output_files_test.cc fem/fem_test_main.cc)
target_link_libraries(coupling_output_files_test femxdem_coupling GTest::gtest)
deal_ii_setup_target(coupling_output_files_test)
add_test(NAME coupling.output_files COMMAND coupling_output_files_test)
set_tests_properties(coupling.output_files PROPERTIES LABELS "coupling;fem")
add_executable(coupling_one_element_test coupling/one_element_test.cc fem/fem_test_main.cc)
target_link_libraries(coupling_one_element_test femxdem_coupling GTest::gtest)
deal_ii_setup_target(coupling_one_element_test)
add_test(NAME coupling.one_element COMMAND coupling_one_element_test WORKING_DIRECTORY ${FEMXDEM_COUPLING_DIR})
set_tests_properties(coupling.one_element PROPERTIES FIXTURES_REQUIRED dem_sample LABELS coupling
                     ENVIRONMENT FEMXDEM_SAMPLE=${FEMXDEM_COUPLING_DIR}/sample_150.h5)
# Cost-weighted partition: on 2 ranks each carries about half the cost
# (largest / mean about 1.00; a partition by cells would give ~1.99).
add_test(NAME app.bvp.cost_partition
         COMMAND bash -c "sed -e \"s|@SAMPLE@|$1|\" -e 's|@DIR@|partition_out|' $2 > partition.prm && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 $0 partition.prm && echo PARTITION_RUN_OK"
                 $<TARGET_FILE:femxdem-bvp> ${FEMXDEM_COUPLING_DIR}/sample_150.h5
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/bvp_partition.prm
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(app.bvp.cost_partition PROPERTIES FIXTURES_REQUIRED dem_sample PROCESSORS 2
                     PASS_REGULAR_EXPRESSION "partition: material-point cost per rank [0-9.e+]+, [0-9.e+]+ \\(largest / mean 1\\.0[0-5]\\).*PARTITION_RUN_OK")
# Extreme inputs (issue 14, section 3), the quick cases: each finishes with
# finite tables or is refused naming the cause; never a crash, hang or NaN.
add_test(NAME stability.extreme_inputs_smoke
         COMMAND ${FEMXDEM_PYTHON} ${PROJECT_SOURCE_DIR}/benchmarks/stability/extreme_inputs.py
                 --build ${PROJECT_BINARY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/extreme_smoke
                 --timeout 120 --sample ${FEMXDEM_COUPLING_DIR}/sample_150.h5
                 --only "confinement 100 MPa,size ratio 10 (400 spheres),bonds 1000x stronger,pressure beyond strength,ramp that inverts an element")
set_tests_properties(stability.extreme_inputs_smoke PROPERTIES FIXTURES_REQUIRED dem_sample
                     LABELS stability PROCESSORS 2
                     PASS_REGULAR_EXPRESSION "5 of 5 cases finished or refused with the cause named")
# A run stopped at the Minimum step leaves a checkpoint of its last
# converged state and resumes from it with a smaller Minimum step.
add_test(NAME app.bvp.minimum_step_checkpoint
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_minimum_step_checkpoint.sh
                 $<TARGET_FILE:femxdem-bvp> ${FEMXDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/apps/bvp_ranks.prm
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(app.bvp.minimum_step_checkpoint PROPERTIES
                     LABELS "app;stability" PASS_REGULAR_EXPRESSION MINIMUM_STEP_CHECKPOINT_OK)
add_test(NAME coupling.restart
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coupling/check_restart.sh $<TARGET_FILE:femxdem-bvp>
                 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/two_cells.prm ${FEMXDEM_COUPLING_DIR}/sample_150.h5
         WORKING_DIRECTORY ${FEMXDEM_COUPLING_DIR})
add_test(NAME coupling.ranks_and_threads
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coupling/check_ranks.sh $<TARGET_FILE:femxdem-bvp>
                 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/two_cells.prm ${FEMXDEM_COUPLING_DIR}/sample_150.h5
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/compare_tsv.py ${FEMXDEM_PYTHON}
         WORKING_DIRECTORY ${FEMXDEM_COUPLING_DIR})
set_tests_properties(coupling.restart PROPERTIES FIXTURES_REQUIRED dem_sample LABELS coupling
                     PASS_REGULAR_EXPRESSION RESTART_OK)
set_tests_properties(coupling.ranks_and_threads PROPERTIES FIXTURES_REQUIRED dem_sample LABELS coupling
                     PASS_REGULAR_EXPRESSION RANKS_AND_THREADS_AGREE PROCESSORS 2)
add_test(NAME coupling.tangents
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coupling/check_tangents.sh $<TARGET_FILE:femxdem-bvp>
                 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/two_cells.prm ${FEMXDEM_COUPLING_DIR}/sample_150.h5
                 ${FEMXDEM_PYTHON}
         WORKING_DIRECTORY ${FEMXDEM_COUPLING_DIR})
set_tests_properties(coupling.tangents PROPERTIES FIXTURES_REQUIRED dem_sample LABELS coupling
                     PASS_REGULAR_EXPRESSION TANGENTS_AGREE)
add_test(NAME coupling.history_and_fields
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coupling/check_history.sh $<TARGET_FILE:femxdem-bvp>
                 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/two_cells.prm ${FEMXDEM_COUPLING_DIR}/sample_150.h5
                 ${FEMXDEM_PYTHON}
         WORKING_DIRECTORY ${FEMXDEM_COUPLING_DIR})
set_tests_properties(coupling.history_and_fields PROPERTIES FIXTURES_REQUIRED dem_sample LABELS coupling
                     PASS_REGULAR_EXPRESSION HISTORY_OK)

# The stability sweeps' smoke version (label stability): each numerical
# parameter of the DEM reaches the RVE and the time step is converged.
add_test(NAME stability.sweeps_smoke
         COMMAND ${FEMXDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/stability/check_sweeps_smoke.py
                 ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/stability_smoke)
set_tests_properties(stability.sweeps_smoke PROPERTIES LABELS stability)
# benchmarks/stability/run_all.sh (every study with one command): its dry
# run lists every study of the README's table and names scripts that exist.
add_test(NAME stability.run_all_dry
         COMMAND ${FEMXDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/stability/check_run_all.py ${PROJECT_BINARY_DIR})
set_tests_properties(stability.run_all_dry PROPERTIES LABELS stability PASS_REGULAR_EXPRESSION RUN_ALL_OK)

# The time-vs-error benchmark's smoke grid (label bench_smoke): the script
# runs and its rows are complete; the figures are benchmarks/time_vs_error.
add_test(NAME bench_smoke.time_vs_error
         COMMAND ${FEMXDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_time_vs_error_smoke.py
                 ${CMAKE_BINARY_DIR} ${FEMXDEM_COUPLING_DIR}/sample_150.h5
                 ${CMAKE_CURRENT_BINARY_DIR}/time_vs_error_smoke)
set_tests_properties(bench_smoke.time_vs_error PROPERTIES FIXTURES_REQUIRED dem_sample
                     LABELS bench_smoke PASS_REGULAR_EXPRESSION "4 complete rows and 2 plots")

# Hostile inputs (issue 13): each is refused with exit code 1 (never 0, never
# a signal: expect_failure.sh) and a message naming what is wrong. Label
# hostile, so that the count of clean refusals can only rise.
set(hostile_dir ${CMAKE_CURRENT_SOURCE_DIR}/apps/hostile)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/hostile_work)
# femxdem_hostile(name regex [OWN_OUTPUT] command...): femxdem-bvp and
# femxdem-rve get --output in the build tree (a .prm's relative
# Output/Directory starts at its folder, here the source tree), unless
# OWN_OUTPUT (the test is about the .prm's Output/Directory).
function(femxdem_hostile name regex)
  set(command ${ARGN})
  list(FIND command OWN_OUTPUT own)
  if(own GREATER -1)
    list(REMOVE_ITEM command OWN_OUTPUT)
  else()
    list(GET command 0 app)
    if(app STREQUAL "$<TARGET_FILE:femxdem-bvp>" OR app STREQUAL "$<TARGET_FILE:femxdem-rve>")
      list(INSERT command 1 --output ${CMAKE_CURRENT_BINARY_DIR}/hostile_work/${name})
    endif()
  endif()
  add_test(NAME hostile.${name} COMMAND ${expect_failure} ${command}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/hostile_work)
  set_tests_properties(hostile.${name} PROPERTIES LABELS "hostile;app"
                       PASS_REGULAR_EXPRESSION "${regex}"
                       FAIL_REGULAR_EXPRESSION "${refused_badly}")
endfunction()
set(bvp $<TARGET_FILE:femxdem-bvp>)
set(rve $<TARGET_FILE:femxdem-rve>)
femxdem_hostile(bvp.threads_zero "option --threads: '0' is not a positive integer" ${bvp} --threads 0 ${hostile_dir}/valid.prm)
femxdem_hostile(bvp.threads_negative "option --threads: '-1' is not a positive integer" ${bvp} --threads -1 ${hostile_dir}/valid.prm)
femxdem_hostile(bvp.max_steps_zero "option --max-steps: '0' is not a positive integer" ${bvp} --max-steps 0 ${hostile_dir}/valid.prm)
femxdem_hostile(bvp.max_steps_negative "option --max-steps: '-3' is not a positive integer" ${bvp} --max-steps -3 ${hostile_dir}/valid.prm)
femxdem_hostile(bvp.two_files "expected one .prm file, got 2 arguments" ${bvp} ${hostile_dir}/valid.prm ${hostile_dir}/valid.prm)
femxdem_hostile(bvp.unknown_option "unknown option '--bogus'" ${bvp} --bogus ${hostile_dir}/valid.prm)
femxdem_hostile(bvp.no_file "no .prm file given" ${bvp})
femxdem_hostile(bvp.directory "'${hostile_dir}' is a directory" ${bvp} ${hostile_dir})
femxdem_hostile(rve.directory "'${hostile_dir}' is a directory" ${rve} ${hostile_dir})
femxdem_hostile(bvp.empty "empty.prm' sets no entry" ${bvp} ${hostile_dir}/empty.prm)
femxdem_hostile(rve.empty "empty.prm' sets no entry" ${rve} ${hostile_dir}/empty.prm)
femxdem_hostile(bvp.duplicate_entry "line 15: 'Time stepping/End time' is already set on line 13" ${bvp} ${hostile_dir}/duplicate_entry.prm)
femxdem_hostile(rve.duplicate_entry "line 15: 'Time stepping/End time' is already set on line 13" ${rve} ${hostile_dir}/duplicate_entry.prm)
femxdem_hostile(rve.two_files "expected one .prm file, got 2 arguments" ${rve} ${hostile_dir}/valid.prm ${hostile_dir}/valid.prm)
femxdem_hostile(bvp.pressure_missing_id "Pressures: '7: 1e4': the mesh has no boundary id 7 \\(its boundary ids: 0, 1, 2, 3, 4, 5\\)" ${bvp} ${hostile_dir}/pressure_missing_id.prm)
femxdem_hostile(bvp.dirichlet_missing_id "Dirichlet boundaries: '9: z: -1e-3\\*t': the mesh has no boundary id 9" ${bvp} ${hostile_dir}/dirichlet_missing_id.prm)
femxdem_hostile(bvp.dirichlet_twice "both prescribe component z of boundary id 5" ${bvp} ${hostile_dir}/dirichlet_twice.prm)
femxdem_hostile(bvp.pressure_on_fixed_face "Pressures: '5: 1e4': boundary id 5 has all three displacement components prescribed" ${bvp} ${hostile_dir}/pressure_on_fixed_face.prm)
femxdem_hostile(bvp.no_dirichlet "Dirichlet boundaries is empty" ${bvp} ${hostile_dir}/no_dirichlet.prm)
# Accepted, not refused: a UTF-8 byte-order mark, and --version.
add_test(NAME hostile.bvp.byte_order_mark
         COMMAND bash -c "printf '\\xEF\\xBB\\xBF' > bom.prm && cat $1 >> bom.prm && $0 bom.prm && echo BOM_EXIT_0" ${bvp} ${hostile_dir}/valid.prm
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/hostile_work)
set_tests_properties(hostile.bvp.byte_order_mark PROPERTIES LABELS "hostile;app"
                     PASS_REGULAR_EXPRESSION "done: 1 steps.*BOM_EXIT_0")
foreach(app bvp rve)
  add_test(NAME hostile.${app}.version
           COMMAND bash -c "$0 --version && echo VERSION_EXIT_0" ${${app}})
  set_tests_properties(hostile.${app}.version PROPERTIES LABELS "hostile;app"
                       PASS_REGULAR_EXPRESSION "femxdem-${app} \\(femxdem\\) revision [0-9a-f]+.*, build type.*VERSION_EXIT_0")
endforeach()
add_test(NAME hostile.bvp.fresh_run_outputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_fresh_run_outputs.sh ${bvp} ${hostile_dir}/valid.prm)
set_tests_properties(hostile.bvp.fresh_run_outputs PROPERTIES LABELS "hostile;app"
                     PASS_REGULAR_EXPRESSION FRESH_RUN_OUTPUTS_OK)
# Which outputs go through a temporary name and a rename, and which (VTU,
# PVTU, HDF5/XDMF fields) are written directly (README.md, Conventions):
# the system calls of a 1-step run (strace; skipped without it).
add_test(NAME app.bvp.outputs_renamed
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_outputs_renamed.sh ${bvp} ${hostile_dir}/valid.prm)
set_tests_properties(app.bvp.outputs_renamed PROPERTIES LABELS app SKIP_RETURN_CODE 77
                     PASS_REGULAR_EXPRESSION OUTPUTS_RENAMED_OK)
add_test(NAME hostile.bvp.max_steps_checkpoint
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_max_steps_checkpoint.sh ${bvp} ${hostile_dir}/valid.prm)
set_tests_properties(hostile.bvp.max_steps_checkpoint PROPERTIES LABELS "hostile;app"
                     PASS_REGULAR_EXPRESSION MAX_STEPS_CHECKPOINT_OK
                     FAIL_REGULAR_EXPRESSION NO_CHECKPOINT_MESSAGE)
# A mesh that cannot be read: one line naming the file and deal.II's reason,
# not its developer banner and stack trace.
femxdem_hostile(bvp.mesh_unreadable "broken.msh' is not a readable Gmsh mesh: The string <.Nodes> is not recognized" ${bvp} ${hostile_dir}/mesh_unreadable.prm)
set_property(TEST hostile.bvp.mesh_unreadable APPEND PROPERTY FAIL_REGULAR_EXPRESSION "Stacktrace")
# A Gmsh mesh without boundary tags (every face id 0): the conditions on the
# ids it lacks are refused before the first step, naming the ids it has.
femxdem_hostile(bvp.mesh_untagged "'4: xyz': the mesh has no boundary id 4 \\(its boundary ids: 0\\)" ${bvp} ${hostile_dir}/untagged_mesh.prm)
# A DEM time step above the critical one, or a million times below it:
# refused at the start, naming both (not NaN widths or a minute of steps).
femxdem_hostile(rve.time_step_large "Time step = 0.001 s is above the critical time step [0-9.e-]+ s" ${rve} ${hostile_dir}/rve_time_step_large.prm)
# The same refusal leaves no series.tsv, no .part file and no nan or inf in
# any file written (label stability too: issue 14's time step above critical).
add_test(NAME hostile.rve.time_step_large_outputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_rve_refused_outputs.sh ${rve}
                 ${hostile_dir}/rve_time_step_large.prm "Time step = 0.001 s is above the critical time step")
set_tests_properties(hostile.rve.time_step_large_outputs PROPERTIES LABELS "hostile;app;stability"
                     PASS_REGULAR_EXPRESSION REFUSED_CLEANLY)
femxdem_hostile(rve.time_step_tiny "Time step = 1e-300 s is below 1e-6 of the critical time step" ${rve} ${hostile_dir}/rve_time_step_tiny.prm)
# femxdem-rve-analyze: a series of another test passed as --ctt is refused.
femxdem_hostile(rve_analyze.not_a_ctt "isotropic_series.tsv' is not a conventional triaxial test \\(--ctt\\)"
                $<TARGET_FILE:femxdem-rve-analyze> --output hostile_analysis --ctt ${hostile_dir}/isotropic_series.tsv
                ${hostile_dir}/isotropic_series.tsv ${hostile_dir}/isotropic_series.tsv ${hostile_dir}/isotropic_series.tsv)

# compare_tsv.py (the rank and thread comparisons) fails on every kind of
# difference: NaN, Inf, extra cells, empty tables (label meta).
add_test(NAME meta.compare_tsv
         COMMAND ${FEMXDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_compare_tsv.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/compare_tsv.py)
set_tests_properties(meta.compare_tsv PROPERTIES LABELS meta PASS_REGULAR_EXPRESSION COMPARE_TSV_OK)
# compare_vtu.py (the VTU part of the rank and thread comparisons) decodes a
# real femxdem-bvp VTU right and fails on a changed value, a NaN, a missing
# or moved cell, a missing array, piece or step (label meta).
add_test(NAME meta.compare_vtu
         COMMAND ${FEMXDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_compare_vtu.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/compare_vtu.py $<TARGET_FILE:femxdem-bvp>)
set_tests_properties(meta.compare_vtu PROPERTIES LABELS meta PASS_REGULAR_EXPRESSION COMPARE_VTU_OK)
# Output places that take no files, found before any work is done.
# An error of rank 1 alone is printed (naming the rank) before the abort.
add_test(NAME hostile.bvp.rank_only_error
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_rank_only_error.sh ${bvp} ${hostile_dir}/valid.prm ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_failure.sh
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/hostile_work)
set_tests_properties(hostile.bvp.rank_only_error PROPERTIES LABELS "hostile;app" PROCESSORS 2
                     PASS_REGULAR_EXPRESSION "RANK_ERROR_PRINTED")
femxdem_hostile(bvp.output_unwritable "Output/Directory = '/proc': cannot write files there" OWN_OUTPUT ${bvp} ${hostile_dir}/output_unwritable.prm)
femxdem_hostile(rve.output_unwritable "Output/Directory = '/proc': cannot write files there" OWN_OUTPUT ${rve} ${hostile_dir}/rve_output_unwritable.prm)
femxdem_hostile(rve.save_sample_unwritable "Sample/Save sample \\(the folder of '/proc/sample.h5'\\) = '/proc': cannot write files there" ${rve} ${hostile_dir}/save_sample_unwritable.prm)
femxdem_hostile(bvp.duplicate_upper_case "line 10: 'Material 0/Model' is already set on line 6" ${bvp} ${hostile_dir}/duplicate_upper_case.prm)
femxdem_hostile(bvp.not_a_regular_file "'/dev/zero' is not a regular file" ${bvp} /dev/zero)
femxdem_hostile(bvp.option_twice "option --threads given twice" ${bvp} --threads 1 --threads 2 ${hostile_dir}/valid.prm)

# Reliability tests of issue 13 (refusals of bad inputs and faults), kept in
# their own file.
include(${CMAKE_CURRENT_SOURCE_DIR}/reliability.cmake)
