# The headless command line `triax` (run, series, bench, render, config).
find_package(CLI11 REQUIRED)
add_executable(triax
  main.cpp
  config_options.cpp
  progress_line.cpp
  run_session.cpp
  run_command.cpp
  series_command.cpp
  bench_command.cpp
  config_command.cpp
  render_command.cpp
  checkpointing.cpp
  resume_command.cpp)
target_link_libraries(triax PRIVATE triax_engine triax_formats triax_render CLI11::CLI11)
