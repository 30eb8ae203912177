# `triax`, the headless command line: one file per subcommand on top of the libraries.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
add_executable(triax
  # the command line itself: subcommand list, shared options, exit codes
  main.cpp
  config_options.cpp
  # one run and its console: the session adapter, the progress line, Ctrl-C
  run_session.cpp
  progress_line.cpp
  interrupt_flag.cpp
  # single runs
  run_command.cpp
  series_command.cpp
  resume_command.cpp
  config_command.cpp
  # many runs (app/studies)
  sweep_command.cpp
  calibrate_command.cpp
  reach_command.cpp
  calibration_farm.cpp
  # pictures: off-screen frames and movies (a damaged results.h5 read in a child process),
  # figures
  render_command.cpp
  render_panels.cpp
  child_probe.cpp
  plot_command.cpp
  # the teaching scenes, their movies and the lesson set's index.html
  lesson_command.cpp
  lesson_movie.cpp
  lesson_set.cpp
  # engine throughput and the state hash
  bench_command.cpp)
target_link_libraries(triax PRIVATE
  triax_engine triax_formats triax_session triax_studies
  triax_render triax_plots
  triax_lessons triax_lesson_files
  CLI11::CLI11 nlohmann_json::nlohmann_json)
