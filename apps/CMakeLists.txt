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

# femxdem_version.h (git revision, build type) for --version, refreshed at
# every build.
add_custom_target(femxdem_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/femxdem_version.h
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/femxdem_version.h
  COMMENT "femxdem revision for --version")
foreach(app femxdem-rve femxdem-bvp femxdem-rve-analyze)
  add_dependencies(${app} femxdem_version)
  target_include_directories(${app} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
