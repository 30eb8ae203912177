# The headless command line `triax` (run, series, bench, render, config).
find_package(CLI11 REQUIRED)
add_executable(triax
  main.cpp
  config_options.cpp
  progress_line.cpp
  interrupt_flag.cpp
  run_session.cpp
  run_command.cpp
  series_command.cpp
  bench_command.cpp
  config_command.cpp
  render_command.cpp
  sweep_command.cpp
  plot_command.cpp
  render_panels.cpp
  child_probe.cpp
  resume_command.cpp)
target_link_libraries(triax PRIVATE triax_engine triax_formats triax_session triax_render CLI11::CLI11)
# `triax calibrate` (app/studies).
target_sources(triax PRIVATE calibrate_command.cpp)
target_link_libraries(triax PRIVATE triax_studies)
target_link_libraries(triax PRIVATE triax_plots)
# `triax lesson` (the teaching scenes, engine/lessons/).
target_sources(triax PRIVATE lesson_command.cpp)
target_link_libraries(triax PRIVATE triax_lessons triax_lesson_files)
