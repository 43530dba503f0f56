add_executable(femxdem-dem-throughput dem_throughput/dem_throughput.cc)
target_link_libraries(femxdem-dem-throughput PRIVATE femxdem_dem)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(femxdem-contact-kernel contact_kernel/contact_kernel.cc)
  target_link_libraries(femxdem-contact-kernel PRIVATE femxdem_dem benchmark::benchmark_main)
endif()
