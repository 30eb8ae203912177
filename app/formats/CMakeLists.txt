# File formats at the app edge: results.h5 and checkpoint.h5 (HDF5), TOML configs, CSV,
# JSON, XDMF. Needs only the engine's headers (plain data structs) and its state digest.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

add_library(triax_formats STATIC)
target_sources(triax_formats PRIVATE
  # The HDF5 layer: the only code that includes hdf5.h (C API).
  hdf5/object.cpp hdf5/dataset.cpp hdf5/easy.cpp
  # Integrity on that layer: Fletcher-32, checksummed metadata, implausible storage.
  hdf5/integrity.cpp
  # results.h5: writer, reader, its tables and attribute digests; curve.csv, summary.json.
  results_writer.cpp results_reader.cpp results_tables.cpp results_checksums.cpp
  results_text.cpp
  # checkpoint.h5 (`triax resume`).
  checkpoint_file.cpp
  # TOML run configs.
  config_file.cpp
  # Plain column tables (CSV + HDF5), e.g. calibration's evaluations.
  table_file.cpp
  # results.xdmf for ParaView and the derived snapshot fields it points at.
  xdmf_file.cpp snapshot_fields.cpp
  # Lesson presets (assets/lessons/*.toml) and outputs (lesson.json, curve.csv).
  lesson_files.cpp)
target_include_directories(triax_formats PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(triax_formats
  PUBLIC triax_engine
  PRIVATE hdf5::hdf5 tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_features(triax_formats PUBLIC cxx_std_20)
target_compile_definitions(triax_formats PRIVATE TRIAX_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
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
