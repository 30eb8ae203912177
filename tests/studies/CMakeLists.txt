# Studies (issue 11): sweep tables, the farm's API as `triax calibrate` will use it
# (in-memory batches, failures, stop), shared samples; the calibration's inputs and its
# mapping between fidelity levels (analytic evaluator). One executable per test_*.cpp.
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
