# The renderer: scene building (pure C++), GL 3.3 core drawing, OSMesa / GLFW / null back
# ends, PNG and ffmpeg movie output. Depends on the engine's snapshot headers only (not on
# the engine library, HDF5 or ImGui).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(glfw3 3.3 REQUIRED)

# glad2 loader generated at build time from the specs bundled with python3-glad
# (--reproducible: no network). One copy for the whole project: the studio links
# triax_glad too (through triax_render) instead of generating its own.
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(TRIAX_GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${TRIAX_GLAD_DIR}/src/gl.c ${TRIAX_GLAD_DIR}/include/glad/gl.h
         ${TRIAX_GLAD_DIR}/include/KHR/khrplatform.h
  COMMAND ${GLAD_EXECUTABLE} --reproducible --api gl:core=3.3 --extensions=
          --out-path ${TRIAX_GLAD_DIR} c
  COMMENT "Generating the glad2 GL 3.3 core loader"
  VERBATIM)
add_library(triax_glad STATIC ${TRIAX_GLAD_DIR}/src/gl.c)
target_include_directories(triax_glad PUBLIC ${TRIAX_GLAD_DIR}/include)
set_target_properties(triax_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(triax_render STATIC
  colormap.cpp
  color_mode.cpp
  camera.cpp
  scene.cpp
  image.cpp
  overlay.cpp
  gl_renderer.cpp
  gl_program.cpp
  offscreen_target.cpp
  backend_null.cpp
  backend_osmesa.cpp
  backend_glfw.cpp
  movie_writer.cpp
  frame_recorder.cpp
  # A lesson's picture (engine/lessons/lesson_scene.hpp, header only) over its spheres.
  lesson_scene_renderer.cpp)
target_include_directories(triax_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(triax_render
  PUBLIC Eigen3::Eigen triax_glad
  PRIVATE PkgConfig::OSMESA glfw stb)
target_include_directories(triax_render PRIVATE /usr/include/stb)
target_compile_features(triax_render PUBLIC cxx_std_20)

# Benchmark: ms/frame for the shared 10,648-sphere packing off-screen.
add_executable(triax-render-bench ${PROJECT_SOURCE_DIR}/bench/render_bench.cpp)
target_link_libraries(triax-render-bench PRIVATE triax_render)
target_compile_definitions(triax-render-bench PRIVATE TRIAX_SHARED_DIR="${TRIAX_SHARED_DIR}")
target_compile_definitions(triax-render-bench PRIVATE TRIAX_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
