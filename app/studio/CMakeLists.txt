# triax-studio: the Dear ImGui desktop app (GLFW + OpenGL 3.3). The simulation runs in its
# own thread (simulation_thread.*); everything else here runs on the GUI thread.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# OpenGL loader: glad2 generated at build time (bundled specs, no network). The renderer
# may bring its own; then we use that one so the executable holds a single loader.
if(TARGET triax_glad)
  set(TRIAX_STUDIO_GLAD triax_glad)
else()
  find_program(GLAD_EXECUTABLE glad REQUIRED)
  set(_glad_dir ${CMAKE_CURRENT_BINARY_DIR}/glad)
  add_custom_command(
    OUTPUT ${_glad_dir}/include/glad/gl.h ${_glad_dir}/src/gl.c
    COMMAND ${GLAD_EXECUTABLE} --reproducible --api gl:core=3.3 --extensions= --out-path
            ${_glad_dir} c
    COMMENT "Generating the glad2 GL 3.3 core loader (studio)"
    VERBATIM)
  add_library(triax_studio_glad STATIC ${_glad_dir}/src/gl.c)
  target_include_directories(triax_studio_glad PUBLIC ${_glad_dir}/include)
  target_link_libraries(triax_studio_glad PUBLIC ${CMAKE_DL_LIBS})
  set(TRIAX_STUDIO_GLAD triax_studio_glad)
endif()

# What runs off the GUI thread and knows nothing of GL or ImGui: the simulation thread and
# the lesson thread (also built alone by the tests, under ThreadSanitizer).
add_library(triax_studio_core STATIC simulation_thread.cpp lesson_thread.cpp)
target_include_directories(triax_studio_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(triax_studio_core PUBLIC triax_engine triax_lessons)

# Files read in a helper process (the studio itself, --replay-helper), so that a damaged
# results.h5 ends the helper, not the studio: also linked by tests/studio.
add_library(triax_studio_replay STATIC replay_source.cpp helper_process.cpp)
target_include_directories(triax_studio_replay PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(triax_studio_replay PUBLIC triax_engine triax_formats Threads::Threads)

# The ImGui OpenGL3 back end is compiled from the Debian package's source against glad:
# the copy inside libimgui.a brings its own loader, which fails under OSMesa.
set(_imgui_gl3_src /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
add_library(triax_studio_imgui_gl3 STATIC ${_imgui_gl3_src})
target_compile_definitions(triax_studio_imgui_gl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(triax_studio_imgui_gl3 PRIVATE -include glad/gl.h -w)
target_include_directories(triax_studio_imgui_gl3 PRIVATE /usr/include/imgui/backends)
target_link_libraries(triax_studio_imgui_gl3 PUBLIC ${TRIAX_STUDIO_GLAD} PkgConfig::IMGUI)

add_executable(triax-studio
  # the application: window, frame loop, command queue, the scripted mode (--script)
  main.cpp
  studio_app.cpp
  script_runner.cpp
  asset_paths.cpp
  status_bar.cpp
  # one file per panel
  parameters_panel.cpp
  run_panel.cpp
  plots_panel.cpp
  plot.cpp
  runs_panel.cpp
  fabric_panel.cpp
  files_panel.cpp
  view3d_panel.cpp
  view3d_window.cpp
  lessons_panel.cpp
  sweep_panel.cpp
  calibrate_panel.cpp
  # what the panels drive in the background: sweeps, calibration (its state, curves and
  # report), saved runs and checkpoints (a probe process checks a checkpoint first)
  sweep_session.cpp
  calibrate_session.cpp
  calibrate_state.cpp
  calibrate_curves.cpp
  calibrate_report.cpp
  saved_state.cpp
  probe_process.cpp
  # pictures of the 3D view
  screenshot.cpp
  movie_recorder.cpp)
target_link_libraries(triax-studio PRIVATE
  triax_studio_core triax_studio_replay triax_studio_imgui_gl3
  triax_formats triax_session triax_studies triax_plots triax_lesson_files
  PkgConfig::IMGUI glfw CLI11::CLI11 Threads::Threads)
if(TARGET triax_render)
  target_link_libraries(triax-studio PRIVATE triax_render)
  target_compile_definitions(triax-studio PRIVATE TRIAX_STUDIO_HAVE_RENDER=1)
endif()
# Fallback for finding assets/ when the executable is not beside the source tree.
target_compile_definitions(triax-studio PRIVATE
  TRIAX_STUDIO_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
