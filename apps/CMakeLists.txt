add_executable(femxdem-rve-demo rve_demo/main.cc)
target_link_libraries(femxdem-rve-demo PRIVATE femxdem_dem)
target_compile_options(femxdem-rve-demo PRIVATE ${FEMXDEM_WARNINGS})

add_executable(femxdem-rve rve_element_test/main.cc)
target_link_libraries(femxdem-rve femxdem_coupling)
deal_ii_setup_target(femxdem-rve)

add_executable(femxdem-rve-analyze rve_analyze/main.cc)
target_link_libraries(femxdem-rve-analyze PRIVATE femxdem_dem)
target_compile_options(femxdem-rve-analyze PRIVATE ${FEMXDEM_WARNINGS})

add_executable(femxdem-bvp bvp/main.cc)
target_link_libraries(femxdem-bvp femxdem_coupling)
deal_ii_setup_target(femxdem-bvp)
