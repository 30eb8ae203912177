# The simulation core: Eigen and std::thread only (no GL, no ImGui, no HDF5). Its own thread
# pool (thread_pool.hpp) replaced OpenMP: see the comment there.
file(GLOB TRIAX_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(triax_engine STATIC ${TRIAX_ENGINE_SOURCES})
target_include_directories(triax_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(triax_engine PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_features(triax_engine PUBLIC cxx_std_20)
