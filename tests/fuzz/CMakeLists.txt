# libFuzzer targets (clang only; configured by `make fuzz` with -DTRIAX_FUZZ=ON, which also
# builds the libraries with -fsanitize=fuzzer-no-link,address,undefined). One target per
# reader; seed corpora in corpus/NAME/ (tests/fuzz/README.md).
function(triax_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_${name} ${F_SOURCES})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

triax_add_fuzzer(config SOURCES fuzz_config.cpp LIBS triax_formats)
triax_add_fuzzer(packing SOURCES fuzz_packing.cpp LIBS triax_engine)
find_package(HDF5 REQUIRED COMPONENTS C)
triax_add_fuzzer(results SOURCES fuzz_results.cpp LIBS triax_formats hdf5::hdf5)
triax_add_fuzzer(reference_csv SOURCES fuzz_reference_csv.cpp
                 ${PROJECT_SOURCE_DIR}/app/plots/reference_data.cpp)
triax_add_fuzzer(sweep_table SOURCES fuzz_sweep_table.cpp LIBS triax_studies)
triax_add_fuzzer(calibration_target SOURCES fuzz_calibration_target.cpp LIBS triax_studies)
triax_add_fuzzer(calibration_curves SOURCES fuzz_calibration_curves.cpp LIBS triax_studies)
