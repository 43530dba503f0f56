find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the DEM engine (label dem) and of whole RVE runs (label rve).
function(femxdem_add_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE femxdem_dem GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${FEMXDEM_WARNINGS})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

femxdem_add_gtest(contact_law_test dem dem/contact_law_test.cc)
femxdem_add_gtest(neighbor_search_test dem dem/neighbor_search_test.cc)
femxdem_add_gtest(rve_test rve dem/rve_test.cc)
femxdem_add_gtest(allocation_test rve dem/allocation_test.cc)
femxdem_add_gtest(packing_text_test dem dem/packing_text_test.cc)

# Layering: dem/ must not include deal.II, fem/ or coupling/ headers;
# fem/ must not name DEM types.
add_test(NAME meta.layering
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/meta/check_layering.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(meta.layering PROPERTIES LABELS meta)
