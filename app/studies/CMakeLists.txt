# Studies that drive the engine from above (calibration; sweeps), shared by the CLI and the
# studio. MPI and optimisers live here, never in the engine.
add_library(triax_studies STATIC)
target_include_directories(triax_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(triax_studies PUBLIC cxx_std_20)
include(${CMAKE_CURRENT_SOURCE_DIR}/calibration.cmake)
