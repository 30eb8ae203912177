find_package(GTest REQUIRED)
include(GoogleTest)

# One folder of tests per library; each adds its own executables.
foreach(area engine lessons formats session render cli studio plots)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
# Studies (sweeps, the farm): their own folder.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studies/CMakeLists.txt)
  add_subdirectory(studies)
endif()
