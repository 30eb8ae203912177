# Studies: sweeps (and calibration) drive the engine from above. The evaluation farm runs
# batches of tests locally (threads) or under mpirun; MPI is optional at build time.
find_package(MPI COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

add_library(triax_studies STATIC
  # the farm: batches of jobs run locally (threads) or under mpirun (below), one job a run
  # through app/session, samples prepared once and shared
  farm.cpp
  local_farm.cpp
  run_job.cpp
  sample_cache.cpp
  job_record.cpp
  # sweeps: the table of rows and the report over them (sweep.csv, sweep.h5)
  sweep_table.cpp
  sweep_report.cpp)
target_include_directories(triax_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(triax_studies
  PUBLIC triax_engine triax_formats triax_session Threads::Threads
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
if(MPI_CXX_FOUND)
  target_sources(triax_studies PRIVATE mpi_farm.cpp)
  target_compile_definitions(triax_studies PRIVATE TRIAX_HAVE_MPI=1)
  target_link_libraries(triax_studies PRIVATE MPI::MPI_CXX)
  message(STATUS "triax_studies: MPI back end on (${MPI_CXX_LIBRARY_VERSION_STRING})")
else()
  message(STATUS "triax_studies: MPI not found, sweeps run locally only (--jobs)")
endif()
target_compile_features(triax_studies PUBLIC cxx_std_20)
# `triax calibrate`: the calibration/ folder and NLopt.
add_subdirectory(calibration)
