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

# The simulation thread and the plot maths know nothing of GL/ImGui: they are also built
# alone by the tests (the thread under ThreadSanitizer).
add_library(triax_studio_core STATIC simulation_thread.cpp)
target_include_directories(triax_studio_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(triax_studio_core PUBLIC triax_engine)

# The ImGui OpenGL3 back end is compiled from the Debian package's source against glad:
# the copy inside libimgui.a brings its own loader, which fails under OSMesa.
set(_imgui_gl3_src /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
add_library(triax_studio_imgui_gl3 STATIC ${_imgui_gl3_src})
target_compile_definitions(triax_studio_imgui_gl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(triax_studio_imgui_gl3 PRIVATE -include glad/gl.h -w)
target_include_directories(triax_studio_imgui_gl3 PRIVATE /usr/include/imgui/backends)
target_link_libraries(triax_studio_imgui_gl3 PUBLIC ${TRIAX_STUDIO_GLAD} PkgConfig::IMGUI)

add_executable(triax-studio
  main.cpp
  studio_app.cpp
  plot.cpp
  parameters_panel.cpp
  run_panel.cpp
  plots_panel.cpp
  runs_panel.cpp
  fabric_panel.cpp
  files_panel.cpp
  view3d_panel.cpp
  view3d_window.cpp
  status_bar.cpp
  screenshot.cpp
  movie_recorder.cpp
  asset_paths.cpp
  sweep_session.cpp
  sweep_panel.cpp)
target_link_libraries(triax-studio PRIVATE triax_studio_core triax_formats triax_plots
  triax_studio_imgui_gl3 PkgConfig::IMGUI glfw CLI11::CLI11 Threads::Threads)
target_link_libraries(triax-studio PRIVATE triax_studies)
if(TARGET triax_render)
  target_link_libraries(triax-studio PRIVATE triax_render)
  target_compile_definitions(triax-studio PRIVATE TRIAX_STUDIO_HAVE_RENDER=1)
endif()
# Fallback for finding assets/ when the executable is not beside the source tree.
target_compile_definitions(triax-studio PRIVATE
  TRIAX_STUDIO_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
# The lessons: their thread (no GL) in the core library, their panel in the studio.
target_sources(triax_studio_core PRIVATE lesson_thread.cpp)
target_link_libraries(triax_studio_core PUBLIC triax_lessons)
target_sources(triax-studio PRIVATE lessons_panel.cpp)
target_link_libraries(triax-studio PRIVATE triax_lesson_files)
# Replays and kept files read in a helper process (the studio itself, --replay-helper), and
# the scripted mode (--script): the source library is also linked by tests/studio.
add_library(triax_studio_replay STATIC replay_source.cpp helper_process.cpp)
target_include_directories(triax_studio_replay PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(triax_studio_replay PUBLIC triax_engine triax_formats Threads::Threads)
target_sources(triax-studio PRIVATE script_runner.cpp)
target_link_libraries(triax-studio PRIVATE triax_studio_replay)
# Save state / Continue from checkpoint (checkpoint.h5 and the run folder: app/session).
target_sources(triax-studio PRIVATE saved_state.cpp probe_process.cpp)
target_link_libraries(triax-studio PRIVATE triax_session)
# The Calibrate panel: `triax calibrate` in a background session (calibrate_session), the
# state the panel edits and controls, the curves it shows, what the scripted mode reports,
# and the panel's drawing.
target_sources(triax-studio PRIVATE calibrate_session.cpp calibrate_state.cpp calibrate_curves.cpp
  calibrate_report.cpp calibrate_panel.cpp)
