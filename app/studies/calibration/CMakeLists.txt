# `triax calibrate`: the calibration's parts, by concept (calibration.hpp describes them).
# Sources of the studies library (add_subdirectory from app/studies).
find_package(NLopt REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
target_sources(triax_studies PRIVATE
  # targets and free parameters
  target_table.cpp
  target_curves.cpp
  parameter_space.cpp
  # objective, levels, evaluation and its journal
  objective.cpp
  levels.cpp
  evaluation.cpp
  journal.cpp
  study_setup.cpp
  farm_evaluator.cpp
  log.cpp
  # search strategies
  search/gauss_newton.cpp
  search/blended_level.cpp
  search/reach_carry.cpp
  search/fast.cpp
  search/space_mapping.cpp
  search/refine.cpp
  # reach: what the targets can be, before the search
  reach/verdict.cpp
  reach/response_surface.cpp
  reach/reach.cpp
  reach/reach_files.cpp
  reach/reweight.cpp
  reach/before_search.cpp
  reach/study.cpp
  search/residual_model.cpp
  search/surrogate.cpp
  search/design.cpp
  # report
  report/tables.cpp
  report/verification.cpp
  report/sensitivity.cpp
  report/identifiability.cpp
  report/report.cpp
  # the procedure, and its comparison over contact laws
  run.cpp
  law_comparison.cpp)
target_link_libraries(triax_studies
  PUBLIC triax_engine triax_formats
  PRIVATE NLopt::nlopt nlohmann_json::nlohmann_json Eigen3::Eigen Threads::Threads)
