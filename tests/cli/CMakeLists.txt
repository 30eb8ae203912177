# End-to-end checks of the `triax` command: outputs of a tiny run, exit codes and messages
# for bad input. Each test is a small shell script run against build/bin/triax.
set(TRIAX_BIN $<TARGET_FILE:triax>)
foreach(t run_outputs bad_input series_envelope render_movie checkpoint_resume damaged_results readme_commands)
  add_test(NAME cli_${t}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh ${TRIAX_BIN} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/${t})
  set_tests_properties(cli_${t} PROPERTIES TIMEOUT 600 ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endforeach()
# triax sweep: local jobs, MPI, resume, failures and bad tables, job arrays.
foreach(t sweep_jobs sweep_mpi sweep_resume sweep_failures sweep_array)
  add_test(NAME cli_${t}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh ${TRIAX_BIN} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/${t})
  set_tests_properties(cli_${t} PROPERTIES TIMEOUT 300 ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endforeach()
# `triax lesson` (the teaching scenes).
add_test(NAME cli_lessons
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lessons.sh ${TRIAX_BIN} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/lessons)
set_tests_properties(cli_lessons PROPERTIES TIMEOUT 300 ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
# The lesson movies (sizes, length, drawn regions, themes) and the lesson set's index.html.
add_test(NAME cli_lesson_movies
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lesson_movies.sh ${TRIAX_BIN} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/lesson_movies)
set_tests_properties(cli_lesson_movies PROPERTIES TIMEOUT 300
                     ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
# `triax calibrate`: kn recovered on a fixed tiny packing, resume from the
# journal after a kill, bad target files and bounds, the MPI farm, the sample's porosity,
# measured curves as targets, one preparation protocol for the search and its verification.
foreach(t calibrate_kn calibrate_resume calibrate_bad_input calibrate_mpi calibrate_laws
          calibrate_porosity calibrate_curves calibrate_protocol calibrate_strategy)
  add_test(NAME cli_${t}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh ${TRIAX_BIN} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/${t})
  set_tests_properties(cli_${t} PROPERTIES TIMEOUT 600 ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endforeach()
# `triax reach`: verdicts (reachable, outside, conflicting) on the fixed tiny packing, and
# calibrate's use of them; resume after a kill; bad tables and bounds.
foreach(t reach_verdicts reach_resume reach_bad_input)
  add_test(NAME cli_${t}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh ${TRIAX_BIN} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/${t})
  set_tests_properties(cli_${t} PROPERTIES TIMEOUT 600 ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endforeach()
if(TRIAX_ASAN)  # its mpirun part in Release only, as cli_run_folders' (below)
  set_tests_properties(cli_reach_resume PROPERTIES ENVIRONMENT TRIAX_TEST_NO_MPIRUN=1)
endif()
# Sweep rows resume from their checkpoints after a kill.
add_test(NAME cli_sweep_checkpoint
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_checkpoint.sh ${TRIAX_BIN} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/sweep_checkpoint)
set_tests_properties(cli_sweep_checkpoint PROPERTIES TIMEOUT 300 ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
# Every run folder holds the same files, each results.xdmf opens in ParaView:
# run, sweep (local and mpirun), series, the studio's Save results / Save state, resume.
set(_studio "")
if(TARGET triax-studio)
  set(_studio $<TARGET_FILE:triax-studio>)
endif()
add_test(NAME cli_run_folders
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_folders.sh ${TRIAX_BIN} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/run_folders ${_studio})
set_tests_properties(cli_run_folders PROPERTIES TIMEOUT 300 ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
if(TRIAX_ASAN)  # OpenMPI's plug-ins reach LeakSanitizer (Makefile): mpirun in Release only
  set_tests_properties(cli_run_folders PROPERTIES ENVIRONMENT TRIAX_TEST_NO_MPIRUN=1)
endif()
# Checkpoints across engine versions: physics version (refused, or --allow-other-engine),
# state layout and its fingerprint (always refused). A small tool edits their headers.
add_executable(checkpoint_header checkpoint_header.cpp)
target_link_libraries(checkpoint_header PRIVATE triax_formats)
add_test(NAME cli_checkpoint_versions
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_versions.sh ${TRIAX_BIN}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/checkpoint_versions
                 $<TARGET_FILE:checkpoint_header>)
set_tests_properties(cli_checkpoint_versions PROPERTIES TIMEOUT 300
                     ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
