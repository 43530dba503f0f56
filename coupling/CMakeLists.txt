# femxdem_coupling: joins femxdem_dem and deal.II (parameter files now; the
# RVE material point of issue 5 later).
add_library(femxdem_coupling dem_parameters.cc)
target_include_directories(femxdem_coupling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(femxdem_coupling femxdem_dem femxdem_dem_io)
deal_ii_setup_target(femxdem_coupling)
