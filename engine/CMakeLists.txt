# The simulation core: Eigen and std::thread only (no GL, no ImGui, no HDF5). Its own thread
# pool (thread_pool.hpp) replaced OpenMP: see the comment there.
file(GLOB TRIAX_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The step kernels (force pass, integration) are also built for the x86-64-v3 (AVX2) and v4
# (AVX-512) levels and picked at run time (isa.hpp): the binary stays portable. No FMA
# contraction in any of them (-ffp-contract=off, top level), so all give the same bits.
# Nothing in them reads errno or traps: without those the compiler may vectorise sqrt and
# evaluate both sides of a select (neither changes a result).
set(TRIAX_KERNEL_BASE ${CMAKE_CURRENT_SOURCE_DIR}/kernels.cpp)
set(TRIAX_KERNEL_V3 ${CMAKE_CURRENT_SOURCE_DIR}/kernels_v3.cpp)
set(TRIAX_KERNEL_V4 ${CMAKE_CURRENT_SOURCE_DIR}/kernels_v4.cpp)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(TRIAX_X86_LEVELS ON)
  set_source_files_properties(${TRIAX_KERNEL_V3} PROPERTIES COMPILE_OPTIONS
                              "-march=x86-64-v3;-fno-math-errno;-fno-trapping-math")
  set_source_files_properties(${TRIAX_KERNEL_V4} PROPERTIES COMPILE_OPTIONS
                              "-march=x86-64-v4;-mprefer-vector-width=512;-fno-math-errno;-fno-trapping-math")
else()
  list(REMOVE_ITEM TRIAX_ENGINE_SOURCES ${TRIAX_KERNEL_V3} ${TRIAX_KERNEL_V4})
endif()
set_property(SOURCE ${TRIAX_KERNEL_BASE} APPEND PROPERTY COMPILE_OPTIONS
             "-fno-math-errno;-fno-trapping-math")
# The engine version a checkpoint records (state_archive.hpp): a digest of these sources,
# regenerated whenever one of them changes.
file(GLOB TRIAX_ENGINE_ALL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/*.inc)
set(TRIAX_DIGEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(
  OUTPUT ${TRIAX_DIGEST_DIR}/engine_source_digest.h
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DOUT=${TRIAX_DIGEST_DIR}/engine_source_digest.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/source_digest.cmake
  DEPENDS ${TRIAX_ENGINE_ALL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/source_digest.cmake
  COMMENT "Engine source digest (checkpoint engine version)")
add_library(triax_engine STATIC ${TRIAX_ENGINE_SOURCES} ${TRIAX_DIGEST_DIR}/engine_source_digest.h)
target_include_directories(triax_engine PRIVATE ${TRIAX_DIGEST_DIR})
if(TRIAX_X86_LEVELS)
  target_compile_definitions(triax_engine PRIVATE TRIAX_X86_LEVELS)
endif()
target_include_directories(triax_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(triax_engine PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_features(triax_engine PUBLIC cxx_std_20)
