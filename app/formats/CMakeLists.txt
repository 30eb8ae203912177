# File formats at the app edge: TOML configs (toml++), results.h5 (HDF5 C++), CSV and JSON.
# Needs only the engine's headers (plain data structs), no engine code.
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

add_library(triax_formats STATIC config_file.cpp results_file.cpp checkpoint_file.cpp
            hdf5_integrity.cpp)
target_sources(triax_formats PRIVATE snapshot_fields.cpp xdmf_file.cpp)
target_include_directories(triax_formats PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(triax_formats
  PUBLIC triax_engine
  PRIVATE hdf5::hdf5_cpp hdf5::hdf5 tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_features(triax_formats PUBLIC cxx_std_20)
# Lesson presets (assets/lessons/*.toml) and outputs (lesson.json, curve.csv): apart, so
# that only the lessons' users link the lessons library.
if(TARGET triax_lessons)
  add_library(triax_lesson_files STATIC lesson_files.cpp)
  target_link_libraries(triax_lesson_files
    PUBLIC triax_lessons triax_formats
    PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
  target_compile_definitions(triax_lesson_files PRIVATE
    TRIAX_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
endif()
# The calibration evaluation table (CSV + HDF5).
target_sources(triax_formats PRIVATE table_file.cpp)
