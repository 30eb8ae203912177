# Studio tests: plot/reference maths (plain gtest), the scripted mode under Xvfb (run +
# screenshot check), and the simulation-thread exchange under ThreadSanitizer.

find_package(Threads REQUIRED)

# (1) Plot axis maths and reference CSVs: no GL, no engine.
add_executable(studio_test_plot_axis test_plot_axis.cpp
  ${PROJECT_SOURCE_DIR}/app/plots/plot_axis.cpp
  ${PROJECT_SOURCE_DIR}/app/plots/reference_data.cpp)
target_include_directories(studio_test_plot_axis PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(studio_test_plot_axis PRIVATE GTest::gtest_main)
target_compile_definitions(studio_test_plot_axis PRIVATE
  TRIAX_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(studio_test_plot_axis DISCOVERY_TIMEOUT 60)

# (2) Scripted mode: run quick.toml in a virtual X server, screenshot after a few seconds,
# then check the PNG is not blank and the report says the run advanced.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN AND TARGET triax-studio)
  set(_shot ${CMAKE_CURRENT_BINARY_DIR}/scripted.png)
  set(_report ${CMAKE_CURRENT_BINARY_DIR}/scripted.json)
  add_test(NAME studio_scripted_run
    COMMAND ${CMAKE_COMMAND} -E env LP_NUM_THREADS=2
      ${XVFB_RUN} -a -s "-screen 0 1280x800x24"
      $<TARGET_FILE:triax-studio> --config ${PROJECT_SOURCE_DIR}/assets/configs/quick.toml
      --autorun --screenshot ${_shot} --after-seconds 10 --quit --report ${_report})
  set_tests_properties(studio_scripted_run PROPERTIES TIMEOUT 120 FIXTURES_SETUP studio_shot
    PASS_REGULAR_EXPRESSION "triax-studio: state=(running|finished)")
  add_test(NAME studio_scripted_cleanup COMMAND ${CMAKE_COMMAND} -E rm -f ${_shot} ${_report})
  set_tests_properties(studio_scripted_cleanup PROPERTIES FIXTURES_SETUP studio_shot_clean)
  set_tests_properties(studio_scripted_run PROPERTIES FIXTURES_REQUIRED studio_shot_clean)

  add_executable(studio_test_screenshot test_screenshot.cpp)
  target_include_directories(studio_test_screenshot PRIVATE /usr/include/stb)
  target_link_libraries(studio_test_screenshot PRIVATE GTest::gtest_main stb)
  target_compile_definitions(studio_test_screenshot PRIVATE
    STUDIO_SHOT="${_shot}" STUDIO_REPORT="${_report}")
  add_test(NAME studio_screenshot_check COMMAND studio_test_screenshot)
  set_tests_properties(studio_screenshot_check PROPERTIES FIXTURES_REQUIRED studio_shot)
endif()

# (3) ThreadSanitizer build of the engine <-> GUI exchange: the engine sources and the
# simulation thread compiled again with -fsanitize=thread, driven from another thread.
if(NOT TRIAX_TSAN AND NOT TRIAX_ASAN)  # one sanitizer per binary
  file(GLOB _engine_tsan_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/*.cpp)
  set(_tsan_flags -fsanitize=thread -g -O1)
  add_library(triax_engine_tsan STATIC ${_engine_tsan_sources})
  target_include_directories(triax_engine_tsan PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(triax_engine_tsan PUBLIC Eigen3::Eigen Threads::Threads)
  target_compile_options(triax_engine_tsan PUBLIC ${_tsan_flags})
  target_link_options(triax_engine_tsan PUBLIC -fsanitize=thread)

  add_executable(studio_test_simulation_thread_tsan test_simulation_thread.cpp
    ${PROJECT_SOURCE_DIR}/app/studio/simulation_thread.cpp)
  target_link_libraries(studio_test_simulation_thread_tsan PRIVATE triax_engine_tsan
    GTest::gtest_main)
  add_test(NAME studio_simulation_thread_tsan COMMAND studio_test_simulation_thread_tsan)
  set_tests_properties(studio_simulation_thread_tsan PROPERTIES TIMEOUT 300
    ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1 second_deadlock_stack=1;OMP_NUM_THREADS=1")
endif()

# (4) The Sweep panel in scripted mode: three tiny rows through the farm.
if(XVFB_RUN AND TARGET triax-studio)
  add_test(NAME studio_scripted_sweep
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_scripted.sh $<TARGET_FILE:triax-studio>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scripted_sweep)
  set_tests_properties(studio_scripted_sweep PROPERTIES TIMEOUT 300)
endif()
# (4) The lesson thread (lessons_panel.cpp's engine side) under ThreadSanitizer, and a
# lesson in the scripted mode: `triax-studio --lesson NAME` reports how far it got.
if(NOT TRIAX_TSAN AND NOT TRIAX_ASAN)  # uses triax_engine_tsan (above)
  file(GLOB _lessons_tsan_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/lessons/*.cpp)
  add_executable(studio_test_lesson_thread_tsan test_lesson_thread.cpp
    ${PROJECT_SOURCE_DIR}/app/studio/lesson_thread.cpp ${_lessons_tsan_sources})
  target_link_libraries(studio_test_lesson_thread_tsan PRIVATE triax_engine_tsan GTest::gtest_main)
  add_test(NAME studio_lesson_thread_tsan COMMAND studio_test_lesson_thread_tsan)
  set_tests_properties(studio_lesson_thread_tsan PROPERTIES TIMEOUT 300
    ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1 second_deadlock_stack=1")
endif()
if(XVFB_RUN AND TARGET triax-studio)
  add_test(NAME studio_scripted_lesson
    COMMAND ${CMAKE_COMMAND} -E env LP_NUM_THREADS=2
      ${XVFB_RUN} -a -s "-screen 0 1280x800x24"
      $<TARGET_FILE:triax-studio> --lesson rolling-ball
      --screenshot ${CMAKE_CURRENT_BINARY_DIR}/lesson.png --after-seconds 6 --quit)
  set_tests_properties(studio_scripted_lesson PROPERTIES TIMEOUT 120
    PASS_REGULAR_EXPRESSION "triax-studio: lesson=rolling-ball state=(running|finished) fraction=0\\.[1-9]|fraction=1\\.000")
endif()
# (5) Replays read in a helper process: the helper hands back what the reader
# reads; damaged/truncated files, killed/garbage/hung helpers fail cleanly. No GL.
if(TARGET triax_studio_replay)
  add_executable(studio_test_replay_source test_replay_source.cpp)
  target_link_libraries(studio_test_replay_source PRIVATE triax_studio_replay GTest::gtest)
  gtest_discover_tests(studio_test_replay_source DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endif()
if(XVFB_RUN AND TARGET triax-studio AND TARGET triax)
  add_test(NAME studio_replay_scripted
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/replay_scripted.sh $<TARGET_FILE:triax-studio>
            $<TARGET_FILE:triax> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/replay_scripted)
  set_tests_properties(studio_replay_scripted PROPERTIES TIMEOUT 300)
endif()
# The soak (tests/studio/soak.sh, 200 cycles by default: minutes, run by hand) in a short
# 20-cycle variant: RSS growth, descriptors and helper processes after the cycles.
# Not under AddressSanitizer: its quarantine holds freed memory, so RSS is no measure there.
if(XVFB_RUN AND TARGET triax-studio AND TARGET triax AND NOT TRIAX_ASAN)
  add_test(NAME studio_soak_short
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak.sh $<TARGET_FILE:triax-studio>
            $<TARGET_FILE:triax> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/soak_short 20)
  set_tests_properties(studio_soak_short PROPERTIES TIMEOUT 180)
endif()
# The replay source's worker thread and the GUI thread under ThreadSanitizer (the source and
# the test instrumented; the formats and engine libraries as they are).
if(TARGET triax_studio_replay AND NOT TRIAX_TSAN AND NOT TRIAX_ASAN)
  add_executable(studio_test_replay_source_tsan test_replay_source.cpp
    ${PROJECT_SOURCE_DIR}/app/studio/replay_source.cpp
    ${PROJECT_SOURCE_DIR}/app/studio/helper_process.cpp)
  target_include_directories(studio_test_replay_source_tsan PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(studio_test_replay_source_tsan PRIVATE triax_formats triax_engine
    Threads::Threads GTest::gtest)
  target_compile_options(studio_test_replay_source_tsan PRIVATE -fsanitize=thread -g -O1)
  target_link_options(studio_test_replay_source_tsan PRIVATE -fsanitize=thread)
  add_test(NAME studio_replay_source_tsan COMMAND studio_test_replay_source_tsan)
  set_tests_properties(studio_replay_source_tsan PROPERTIES TIMEOUT 300
    ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1 second_deadlock_stack=1")
endif()
# (6) Save state / Continue from checkpoint in scripted mode: a studio run saved
# mid-shear is finished by `triax resume` and by the studio itself, bitwise the
# uninterrupted `triax run`; damaged and truncated checkpoints are refused in the window.
if(XVFB_RUN AND TARGET triax-studio AND TARGET triax)
  add_test(NAME studio_scripted_save_state
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/save_state_scripted.sh $<TARGET_FILE:triax-studio>
            $<TARGET_FILE:triax> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/save_state)
  set_tests_properties(studio_scripted_save_state PROPERTIES TIMEOUT 300)
endif()
# (7) The Calibrate panel in scripted mode: the panel's result equals `triax
# calibrate`'s for the same arguments, Apply changes the parameters, Stop is Ctrl-C.
if(XVFB_RUN AND TARGET triax-studio AND TARGET triax)
  add_test(NAME studio_scripted_calibrate
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_scripted.sh $<TARGET_FILE:triax-studio>
            $<TARGET_FILE:triax> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scripted_calibrate)
  set_tests_properties(studio_scripted_calibrate PROPERTIES TIMEOUT 300)
endif()
# (8) The Calibrate panel's session polled from another thread, under
# ThreadSanitizer: the session and the test instrumented, the studies library as built.
if(NOT TRIAX_TSAN AND NOT TRIAX_ASAN AND TARGET triax_studies)
  add_executable(studio_test_calibrate_session_tsan test_calibrate_session.cpp
    ${PROJECT_SOURCE_DIR}/app/studio/calibrate_session.cpp)
  target_include_directories(studio_test_calibrate_session_tsan PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(studio_test_calibrate_session_tsan PRIVATE triax_studies triax_formats
    triax_engine GTest::gtest_main)
  target_compile_options(studio_test_calibrate_session_tsan PRIVATE -fsanitize=thread -g -O1)
  target_link_options(studio_test_calibrate_session_tsan PRIVATE -fsanitize=thread)
  target_compile_definitions(studio_test_calibrate_session_tsan PRIVATE
    TRIAX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME studio_calibrate_session_tsan COMMAND studio_test_calibrate_session_tsan)
  set_tests_properties(studio_calibrate_session_tsan PROPERTIES TIMEOUT 300
    ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1 second_deadlock_stack=1;OMP_NUM_THREADS=1")
endif()
