# femxdem_fem: deal.II quasi-static solver with pluggable material points.
# Knows nothing about DEM (ctest meta.layering).
add_library(femxdem_fem
  model_factory.cc
  parameters.cc
  mesh.cc
  quasi_static_solver.cc
  checkpoint.cc
  models/linear_elastic.cc
  models/von_mises.cc)
target_include_directories(femxdem_fem PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(femxdem_fem PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(femxdem_fem ${HDF5_C_LIBRARIES})
deal_ii_setup_target(femxdem_fem)
