# femxdem_coupling: joins femxdem_dem and femxdem_fem (deal.II): parameter
# files of the DEM structs, the RVE mode of femxdem-rve and the DEM RVE
# material point.
add_library(femxdem_coupling dem_parameters.cc rve_element_test.cc
            rve_history.cc rve_material_point.cc rve_state_variables.cc
            rve_tangent.cc run_statistics.cc
            rve_snapshot.cc)
target_include_directories(femxdem_coupling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(femxdem_coupling femxdem_fem femxdem_dem femxdem_dem_io)
deal_ii_setup_target(femxdem_coupling)
