# femxdem_fem: deal.II quasi-static solver with pluggable material points.
# Knows nothing about DEM (ctest meta.layering).
add_library(femxdem_fem
  model_factory.cc
  parameters.cc
  mesh.cc
  quasi_static_solver.cc
  models/linear_elastic.cc
  models/von_mises.cc)
target_include_directories(femxdem_fem PUBLIC ${PROJECT_SOURCE_DIR})
deal_ii_setup_target(femxdem_fem)
