add_executable(femxdem-dem-throughput dem_throughput/dem_throughput.cc)
target_link_libraries(femxdem-dem-throughput PRIVATE femxdem_dem)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(femxdem-contact-kernel contact_kernel/contact_kernel.cc)
  target_link_libraries(femxdem-contact-kernel PRIVATE femxdem_dem benchmark::benchmark_main)
endif()
if(benchmark_FOUND)
  add_executable(femxdem-contact-network contact_network/contact_network.cc)
  target_link_libraries(femxdem-contact-network PRIVATE femxdem_dem femxdem_dem_io benchmark::benchmark_main)
endif()

add_executable(femxdem-relaxation-study quasi_static_rve/relaxation_study.cc)
target_link_libraries(femxdem-relaxation-study PRIVATE femxdem_dem femxdem_dem_io)

add_executable(femxdem-long-hold stability/long_hold.cc)
target_link_libraries(femxdem-long-hold PRIVATE femxdem_dem femxdem_dem_io)
