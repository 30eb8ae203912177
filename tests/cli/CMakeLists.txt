# End-to-end checks of the `triax` command: outputs of a tiny run, exit codes and messages
# for bad input. Each test is a small shell script run against build/bin/triax.
set(TRIAX_BIN $<TARGET_FILE:triax>)
foreach(t run_outputs bad_input series_envelope render_movie checkpoint_resume damaged_results)
  add_test(NAME cli_${t}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh ${TRIAX_BIN} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/${t})
  set_tests_properties(cli_${t} PROPERTIES TIMEOUT 600 ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endforeach()
