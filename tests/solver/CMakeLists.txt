# The solver end to end through the shard executable on 2 ranks: a small 3D impact with damage,
# contact, dumps, fragment tables, checkpoints and a restart. Cheap in the Release build; in the
# sanitizer build (tools/test) it is the solver's run under ASan and UBSan.
add_test(NAME solver_small_impact_3d_np2
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_and_restart.sh ${MPIEXEC_EXECUTABLE}
                 $<TARGET_FILE:shard> ${CMAKE_CURRENT_SOURCE_DIR}/small_impact_3d.toml 2)
set_tests_properties(solver_small_impact_3d_np2 PROPERTIES LABELS solver PROCESSORS 2 TIMEOUT 900
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1")
