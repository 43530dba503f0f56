add_executable(femxdem-rve-demo rve_demo/main.cc)
target_link_libraries(femxdem-rve-demo PRIVATE femxdem_dem)
target_compile_options(femxdem-rve-demo PRIVATE ${FEMXDEM_WARNINGS})
