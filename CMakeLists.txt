cmake_minimum_required(VERSION 3.20)
project(TriaxStudio VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TRIAX_BUILD_STUDIO "Build the Dear ImGui studio (needs GLFW)" ON)
option(TRIAX_BUILD_TESTS "Build the test suite" ON)
option(TRIAX_TSAN "Build with ThreadSanitizer" OFF)
option(TRIAX_ASAN "Build with AddressSanitizer + UndefinedBehaviorSanitizer (CI's second build)" OFF)

# Results must not depend on how the compiler fuses multiply-adds (determinism across
# builds); portable x86-64 baseline unless the user asks for more.
add_compile_options(-ffp-contract=off -Wall -Wextra)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(TRIAX_TSAN)
  add_compile_options(-fsanitize=thread -g)
  add_link_options(-fsanitize=thread)
endif()
if(TRIAX_ASAN)
  # Any finding stops the test that hit it (UBSan too: no recovery).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)

# The shared reference data beside the checkout (tests skip when it is absent).
get_filename_component(TRIAX_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)

option(TRIAX_FUZZ "Build only the readers' libFuzzer targets (clang; make fuzz)" OFF)
if(TRIAX_FUZZ)
  # Only the readers and their fuzz targets, instrumented (tests/fuzz/README.md).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(engine)
  add_subdirectory(app/formats)
  add_subdirectory(app/session)  # below the studies
  # The studies' tables (sweep rows, calibration targets); the MPI farm is not fuzzed.
  set(CMAKE_DISABLE_FIND_PACKAGE_MPI ON)
  add_subdirectory(app/studies)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(app)

if(TRIAX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
