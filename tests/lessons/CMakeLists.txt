# The teaching scenes against their closed forms: one gtest executable per test_*.cpp.
file(GLOB LESSON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${LESSON_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(lessons_${name} ${src})
  target_link_libraries(lessons_${name} PRIVATE triax_lessons GTest::gtest_main)
  gtest_discover_tests(lessons_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
