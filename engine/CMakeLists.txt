# The simulation core: Eigen and std::thread only (no GL, no ImGui, no HDF5), listed by
# concept. The teaching scenes built on it are a library of their own (lessons/).
add_library(triax_engine STATIC)
target_sources(triax_engine PRIVATE
  # State: particles as arrays, the world (set-up and step; its Verlet-list rebuild; what is
  # read off it), the state archive and hash, and the versions a saved state is continued
  # under (physics_version.hpp, state_layout.hpp).
  particles.cpp
  world.cpp
  world_rebuild.cpp
  world_observe.cpp
  world_state.cpp
  state_archive.cpp
  state_hash.cpp
  # Contact detection: slot order, candidate pairs and their contact history.
  pair_search.cpp
  contact_store.cpp
  # Contact laws: normal, tangential and rolling sub-models (paper §2-4).
  contact_law.cpp
  # Integration and the step kernels (force pass, leapfrog), one build per instruction set.
  kernels.cpp
  # Triaxial protocol: the staged test driver and what it measures (macro, fabric).
  triaxial_test.cpp
  triaxial_test_state.cpp
  macro.cpp
  fabric.cpp
  # Packings and sample preparation.
  packing_io.cpp
  sample_generation.cpp
  # Threads and memory: the fork-join pool, huge pages for the large arrays.
  thread_pool.cpp
  huge_pages.cpp)
# The step kernels are also built for the x86-64-v3 (AVX2) and v4 (AVX-512) levels and
# picked at run time (isa.hpp): the binary stays portable. No FMA contraction in any of
# them (-ffp-contract=off, top level), so all give the same bits. Nothing in them reads
# errno or traps: without those the compiler may vectorise sqrt and evaluate both sides
# of a select (neither changes a result).
set_property(SOURCE kernels.cpp APPEND PROPERTY COMPILE_OPTIONS
             "-fno-math-errno;-fno-trapping-math")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(triax_engine PRIVATE kernels_v3.cpp kernels_v4.cpp)
  set_source_files_properties(kernels_v3.cpp PROPERTIES COMPILE_OPTIONS
                              "-march=x86-64-v3;-fno-math-errno;-fno-trapping-math")
  set_source_files_properties(kernels_v4.cpp PROPERTIES COMPILE_OPTIONS
                              "-march=x86-64-v4;-mprefer-vector-width=512;-fno-math-errno;-fno-trapping-math")
  target_compile_definitions(triax_engine PRIVATE TRIAX_X86_LEVELS)
endif()
target_include_directories(triax_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(triax_engine PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_features(triax_engine PUBLIC cxx_std_20)

add_subdirectory(lessons)
