# femxdem_dem: the bonded DEM engine. C++17 + Eigen only: no deal.II, no MPI.
add_library(femxdem_dem
  conventions.cc
  contact_parameters.cc
  laws/bonded_rolling_twisting.cc
  neighbor_search.cc
  periodic_cell.cc
  rve.cc
  sample_generation.cc
  loading.cc
  element_tests.cc
  degradation_fits.cc
  elastic_probe.cc
  contact_network.cc
  io/packing_text.cc
  io/rve_state_bytes.cc
)
# The contact-law registry (the enum ContactLaw, ContactLawKernels, the
# laws' includes), made from the registration line of every
# laws/<name>_kernel.h into the build tree (cmake/contact_law_registry.cmake).
# A new kernel header, or an edit of one, reruns it.
include(${PROJECT_SOURCE_DIR}/cmake/contact_law_registry.cmake)
file(GLOB FEMXDEM_LAW_KERNEL_HEADERS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/laws/*_kernel.h)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${FEMXDEM_LAW_KERNEL_HEADERS})
femxdem_write_contact_law_registry(${CMAKE_CURRENT_SOURCE_DIR}/laws
                                   ${PROJECT_BINARY_DIR}/generated)
target_include_directories(femxdem_dem PUBLIC ${PROJECT_SOURCE_DIR}
                                              ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(femxdem_dem PUBLIC Eigen3::Eigen)
target_compile_features(femxdem_dem PUBLIC cxx_std_17)
target_compile_options(femxdem_dem PRIVATE ${FEMXDEM_WARNINGS})
# The four-lane contact kernel: one translation unit compiled for AVX2
# (without FMA, so that it stays bitwise equal to the scalar law), chosen at
# run time by lanes::avx2_available(); other processors use two lanes.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 FEMXDEM_COMPILER_HAS_MAVX2)
if(FEMXDEM_COMPILER_HAS_MAVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  target_sources(femxdem_dem PRIVATE laws/contact_lanes_avx2.cc)
  set_source_files_properties(laws/contact_lanes_avx2.cc PROPERTIES
                              COMPILE_OPTIONS "-mavx2;-mno-fma;-ffp-contract=off")
  target_compile_definitions(femxdem_dem PRIVATE FEMXDEM_HAVE_AVX2_LANES)
endif()
if(FEMXDEM_NATIVE)
  # With the host's vector units Eigen takes other summation orders, so the
  # scalar law and the lane kernels agree to round-off only (and results
  # differ from the default build's at round-off).
  target_compile_options(femxdem_dem PUBLIC -march=native)
  target_compile_definitions(femxdem_dem PUBLIC FEMXDEM_NATIVE_BUILD)
endif()

# femxdem_dem_io: HDF5 storage of RVE states (samples, checkpoints). Separate
# from femxdem_dem because the HDF5 that deal.II uses is Debian's Open MPI
# build, whose headers pull in mpi.h; the engine itself stays MPI-free.
add_library(femxdem_dem_io io/rve_state_hdf5.cc)
target_link_libraries(femxdem_dem_io PUBLIC femxdem_dem ${HDF5_C_LIBRARIES} MPI::MPI_CXX)
target_include_directories(femxdem_dem_io PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(femxdem_dem_io PUBLIC ${HDF5_C_DEFINITIONS})
target_compile_options(femxdem_dem_io PRIVATE ${FEMXDEM_WARNINGS})
