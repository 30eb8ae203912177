# Renderer tests. They run with DISPLAY unset: the GL ones use OSMesa (no X needed).
set(_render_tests test_scene test_camera test_gl_pixels test_output test_theme)
foreach(name ${_render_tests})
  add_executable(render_${name} ${name}.cpp)
  target_link_libraries(render_${name} PRIVATE triax_render GTest::gtest_main stb)
  target_include_directories(render_${name} PRIVATE /usr/include/stb)
  gtest_discover_tests(render_${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 300 ENVIRONMENT "LP_NUM_THREADS=2"
               ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endforeach()

# The `triax render` glue needs the results reader; test it once that library exists.
if(TARGET triax_formats AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_render_command.cpp)
  add_executable(render_test_render_command test_render_command.cpp
                 ${PROJECT_SOURCE_DIR}/app/cli/render_command.cpp
                 ${PROJECT_SOURCE_DIR}/app/cli/render_panels.cpp
                 ${PROJECT_SOURCE_DIR}/app/cli/child_probe.cpp)
  find_package(CLI11 REQUIRED)
  target_link_libraries(render_test_render_command PRIVATE triax_render triax_formats
                        CLI11::CLI11 GTest::gtest_main)
  target_link_libraries(render_test_render_command PRIVATE triax_plots)
  gtest_discover_tests(render_test_render_command
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 300 ENVIRONMENT "LP_NUM_THREADS=2"
               ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endif()

# A lesson's picture over its spheres (render/lesson_scene_renderer): the lessons build the
# scenes, so this one links them too.
add_executable(render_test_lesson_scene_render test_lesson_scene_render.cpp)
target_link_libraries(render_test_lesson_scene_render PRIVATE triax_render triax_lessons
                      GTest::gtest_main)
gtest_discover_tests(render_test_lesson_scene_render
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300 ENVIRONMENT "LP_NUM_THREADS=2"
             ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
