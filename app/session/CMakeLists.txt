# One run and its folder: the folder's one writer (RunDirectory), the step loop with its
# stop flag, checkpoints and hooks, and checkpoints of a running test. Above the engine and
# the file formats; below the CLI, the studies and the studio (no render, no ImGui, no MPI).
add_library(triax_session STATIC
  run_directory.cpp
  run_loop.cpp
  checkpointing.cpp)
target_include_directories(triax_session PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(triax_session PUBLIC triax_engine triax_formats)
target_compile_features(triax_session PUBLIC cxx_std_20)
