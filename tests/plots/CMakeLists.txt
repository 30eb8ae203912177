# `triax plot` figures, results.xdmf in ParaView, the Python examples and the composed
# movies, on tiny runs (tests/cli/common.sh), with DISPLAY unset.
set(TRIAX_BIN $<TARGET_FILE:triax>)
add_test(NAME plots_figures_xdmf_movies
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plots_figures.sh ${TRIAX_BIN} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/plots_figures)
set_tests_properties(plots_figures_xdmf_movies PROPERTIES TIMEOUT 600
                     ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

# The plot layout (titles inside their area) and the figure themes, without a display.
add_executable(plots_test_plot_layout test_plot_layout.cpp)
target_link_libraries(plots_test_plot_layout PRIVATE triax_plots GTest::gtest_main)
gtest_discover_tests(plots_test_plot_layout DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
