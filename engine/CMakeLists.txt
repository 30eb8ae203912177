# The simulation core: Eigen and OpenMP only (no GL, no ImGui, no HDF5).
file(GLOB TRIAX_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(triax_engine STATIC ${TRIAX_ENGINE_SOURCES})
target_include_directories(triax_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(triax_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_features(triax_engine PUBLIC cxx_std_20)
