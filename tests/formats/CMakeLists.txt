# One gtest executable per test_*.cpp file in this folder; they need only triax_formats.
file(GLOB FORMATS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
find_package(nlohmann_json 3.11 REQUIRED)
foreach(src ${FORMATS_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(formats_${name} ${src})
  target_link_libraries(formats_${name} PRIVATE triax_formats nlohmann_json::nlohmann_json
                                                GTest::gtest_main)
  # The asset configs are loaded from the source tree.
  target_compile_definitions(formats_${name} PRIVATE TRIAX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(formats_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endforeach()
