# femxdem_dem: the bonded DEM engine. C++17 + Eigen only: no deal.II, no MPI.
add_library(femxdem_dem
  conventions.cc
  contact_parameters.cc
  laws/bonded_rolling_twisting.cc
  neighbor_search.cc
  periodic_cell.cc
  rve.cc
  sample_generation.cc
  io/packing_text.cc
)
target_include_directories(femxdem_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(femxdem_dem PUBLIC Eigen3::Eigen)
target_compile_features(femxdem_dem PUBLIC cxx_std_17)
target_compile_options(femxdem_dem PRIVATE ${FEMXDEM_WARNINGS})
if(FEMXDEM_NATIVE)
  target_compile_options(femxdem_dem PUBLIC -march=native)
endif()
