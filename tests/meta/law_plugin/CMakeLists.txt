# meta.law_plugin's project: the engine (a copy of dem/ with the toy law's
# two files added to its laws/) and the check program. check_law_plugin.sh
# writes the copy; nothing here names the toy law but the program.
cmake_minimum_required(VERSION 3.13)
project(femxdem_law_plugin C CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
set(FEMXDEM_WARNINGS -Wall -Wextra -Wpedantic -Werror)
add_subdirectory(dem)
add_executable(toy_law_check toy_law_check.cc)
target_link_libraries(toy_law_check PRIVATE femxdem_dem_io)
if(FEMXDEM_COMPILER_HAS_MAVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  # The engine then has its four-lane unit: the program requires it in use
  # wherever the processor has AVX2.
  target_compile_definitions(toy_law_check PRIVATE FEMXDEM_PLUGIN_HAS_AVX2_UNIT)
endif()
