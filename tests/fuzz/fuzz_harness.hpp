// The pattern every fuzz target follows (tests/fuzz/README.md): the input as text or as a
// file, the reader under test called on it, and the errors the reader promises (a clean
// exception with a message) caught; anything else (a crash, a sanitizer finding, an
// exception of another type, a hang) is a finding. A new reader (a sweep table, a
// calibration target CSV) gets its own fuzz_NAME.cpp with
//   TRIAX_FUZZ_TEXT(text) { parse_my_table(text, "fuzz"); }   // or TRIAX_FUZZ_FILE(path)
// a seed corpus in tests/fuzz/corpus/NAME/ and a line triax_add_fuzzer(NAME ...) in
// tests/fuzz/CMakeLists.txt; `make fuzz` then runs it with the others.
#pragma once
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace triax::fuzz {

// A file holding the input (for readers that take a path), in /dev/shm when it exists.
inline std::string input_file(const uint8_t* data, size_t size) {
  static const std::string path = [] {
    const char* dir = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    return std::string(dir) + "/triax_fuzz_" + std::to_string(::getpid());
  }();
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

}  // namespace triax::fuzz

// The reader's documented errors derive from std::runtime_error (ConfigError,
// PackingError, ResultsError, ...) or std::invalid_argument: they are the expected
// outcome of bad input. std::bad_alloc is not: an input that makes a reader allocate
// without bound is a finding.
#define TRIAX_FUZZ_CATCH                 \
  catch (const std::runtime_error&) {    \
  }                                      \
  catch (const std::invalid_argument&) { \
  }

#define TRIAX_FUZZ_TEXT(text)                                                  \
  static void triax_fuzz_text(const std::string& text);                        \
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {    \
    try {                                                                      \
      triax_fuzz_text(std::string(reinterpret_cast<const char*>(data), size)); \
    }                                                                          \
    TRIAX_FUZZ_CATCH                                                           \
    return 0;                                                                  \
  }                                                                            \
  static void triax_fuzz_text(const std::string& text)

#define TRIAX_FUZZ_FILE(path)                                               \
  static void triax_fuzz_file(const std::string& path);                     \
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { \
    try {                                                                   \
      triax_fuzz_file(triax::fuzz::input_file(data, size));                 \
    }                                                                       \
    TRIAX_FUZZ_CATCH                                                        \
    return 0;                                                               \
  }                                                                         \
  static void triax_fuzz_file(const std::string& path)
