# femxdem: multiscale FEM x DEM for cemented soils.
cmake_minimum_required(VERSION 3.13)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug, Release or RelWithDebInfo" FORCE)
endif()

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II)
deal_ii_initialize_cached_variables()

project(femxdem LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# deal_ii_initialize_cached_variables() empties the per-configuration flags
# (deal_ii_setup_target adds deal.II's own); targets that do not link deal.II
# (femxdem_dem, its tests, benchmarks) get the usual ones here.
if(NOT CMAKE_CXX_FLAGS_RELEASE)
  set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
endif()
if(NOT CMAKE_CXX_FLAGS_RELWITHDEBINFO)
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG")
endif()
if(NOT CMAKE_CXX_FLAGS_DEBUG)
  set(CMAKE_CXX_FLAGS_DEBUG "-O0 -g")
endif()

option(FEMXDEM_NATIVE "Compile the DEM kernels with -march=native" OFF)
option(FEMXDEM_BUILD_TESTS "Build the test suite" ON)
option(FEMXDEM_BUILD_BENCHMARKS "Build the benchmarks" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)

message(STATUS "femxdem: deal.II ${DEAL_II_PACKAGE_VERSION}, Eigen ${Eigen3_VERSION}, "
               "HDF5 ${HDF5_VERSION}, MPI ${MPI_CXX_VERSION}, build type ${CMAKE_BUILD_TYPE}")

# Debian's /usr/bin/python3 sees python3-numpy/matplotlib/h5py; the pyenv one does not.
find_program(FEMXDEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)

set(FEMXDEM_WARNINGS -Wall -Wextra -Wpedantic)

add_subdirectory(dem)
add_subdirectory(fem)
add_subdirectory(coupling)
add_subdirectory(apps)

if(FEMXDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FEMXDEM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
