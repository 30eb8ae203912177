# The session library (app/session): a run's folder and the step loop, on a tiny test.
# One executable per test_*.cpp.
file(GLOB SESSION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${SESSION_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(session_${name} ${src})
  target_link_libraries(session_${name} PRIVATE triax_session GTest::gtest_main)
  gtest_discover_tests(session_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endforeach()
