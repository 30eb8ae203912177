# Studies: sweep tables, the farm's API (in-memory batches, failures, stop), shared samples;
# the calibration's parts (inputs, objective, levels, evaluation and journal, search
# strategies, report) and its whole procedure against the analytic evaluator
# (analytic_evaluator.hpp). One executable per test_*.cpp.
find_package(nlohmann_json 3.11 REQUIRED)
file(GLOB STUDIES_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${STUDIES_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(studies_${name} ${src})
  target_link_libraries(studies_${name} PRIVATE triax_studies nlohmann_json::nlohmann_json
                        GTest::gtest_main)
  target_compile_definitions(studies_${name} PRIVATE TRIAX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(studies_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endforeach()
