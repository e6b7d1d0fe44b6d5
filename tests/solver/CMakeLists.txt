# The solver end to end through the shard executable on 2 ranks: a small 3D impact with damage,
# contact, dumps, fragment tables, checkpoints and a restart. Cheap in the Release build; in the
# sanitizer build (tools/test) it is the solver's run under ASan and UBSan.
shard_mpi_environment(env 2)
add_test(NAME solver_small_impact_3d_np2
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_and_restart.sh ${MPIEXEC_EXECUTABLE}
                 $<TARGET_FILE:shard> ${CMAKE_CURRENT_SOURCE_DIR}/small_impact_3d.toml 2)
set_tests_properties(solver_small_impact_3d_np2 PROPERTIES LABELS solver PROCESSORS 2 TIMEOUT 900
                     ENVIRONMENT "${env}")

# -q drops the progress lines and keeps the header and the summary.
add_test(NAME solver_quiet_keeps_header_and_summary
         COMMAND ${CMAKE_COMMAND} -DSHARD=$<TARGET_FILE:shard>
                 -DDECK=${PROJECT_SOURCE_DIR}/inputs/examples/minimal.toml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/quiet_run -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_quiet_run.cmake)
set_tests_properties(solver_quiet_keeps_header_and_summary PROPERTIES LABELS solver)
