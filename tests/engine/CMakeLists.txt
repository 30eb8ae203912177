# One gtest executable per test_*.cpp file in this folder.
file(GLOB ENGINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${ENGINE_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(engine_${name} ${src})
  target_link_libraries(engine_${name} PRIVATE triax_engine GTest::gtest_main)
  target_compile_definitions(engine_${name} PRIVATE TRIAX_SHARED_DIR="${TRIAX_SHARED_DIR}")
  gtest_discover_tests(engine_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
