# triax_plots: the studio's plot code on a Canvas (ImDrawList, SVG), the figure data
# readers and compositions, and off-screen figures (an ImGui context of its own and a
# software rasteriser: no display, no GL). Shared by the studio, `triax plot` and
# `triax render --with-plots`.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(nlohmann_json 3.11 REQUIRED)
add_library(triax_plots STATIC
  plot_axis.cpp
  reference_data.cpp
  plot.cpp
  imgui_canvas.cpp
  svg_canvas.cpp
  figure_raster.cpp
  figure_data.cpp
  figures_run.cpp
  figures_fabric.cpp
  figures_table.cpp
  figures_calibration.cpp
  figures_identifiability.cpp
  figures_reach.cpp
  figures_progress.cpp)
target_include_directories(triax_plots PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(triax_plots PUBLIC triax_engine triax_render PkgConfig::IMGUI
  PRIVATE triax_formats nlohmann_json::nlohmann_json)
target_compile_definitions(triax_plots PRIVATE
  TRIAX_PLOTS_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
