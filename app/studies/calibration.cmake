# `triax calibrate` (issue 12): target tables, the free-parameter space, the evaluation
# interface and its adapter to the farm, the journal and the algorithm. Included from
# app/studies/CMakeLists.txt into the studies library.
find_package(NLopt REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
target_sources(triax_studies PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/target_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/target_curves.cpp
  ${CMAKE_CURRENT_LIST_DIR}/calibration_space.cpp
  ${CMAKE_CURRENT_LIST_DIR}/calibration_journal.cpp
  ${CMAKE_CURRENT_LIST_DIR}/calibration_farm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/calibration.cpp
  ${CMAKE_CURRENT_LIST_DIR}/law_comparison.cpp)
target_link_libraries(triax_studies
  PUBLIC triax_engine triax_formats
  PRIVATE NLopt::nlopt nlohmann_json::nlohmann_json Eigen3::Eigen Threads::Threads)
