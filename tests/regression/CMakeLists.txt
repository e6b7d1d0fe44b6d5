# Verification problems with analytic references, run through the solver as a user's deck.
file(GLOB SHARD_REGRESSION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(shard_regression_tests ${SHARD_REGRESSION_TESTS} mpi_gtest_main.cpp
               verification_support.cpp)
target_link_libraries(shard_regression_tests PRIVATE shard_lib GTest::gtest)
target_compile_definitions(shard_regression_tests PRIVATE SHARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SHARD_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(shard_regression_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS regression
                     TEST_FILTER "-RankIndependence.*:*Validation.*:Restart.*:FragmentOutput.*")

# The same problems on several ranks must give the same answer as on one. The one-rank
# references are computed once, by rank_independence_reference, and read by every rank count.
set(SHARD_RANK_REFERENCE_DIR ${CMAKE_CURRENT_BINARY_DIR}/rank_reference)
add_test(NAME rank_independence_reference
         COMMAND $<TARGET_FILE:shard_regression_tests>
                 --gtest_filter=RankIndependence.*:-RankIndependence.MigrationKeepsEveryParticleOnce)
set_tests_properties(rank_independence_reference PROPERTIES LABELS "mpi"
                     ENVIRONMENT SHARD_RANK_REFERENCE_DIR=${SHARD_RANK_REFERENCE_DIR}
                     FIXTURES_SETUP rank_reference FIXTURES_REQUIRED rank_reference_dir)
add_test(NAME rank_independence_reference_dir
         COMMAND ${CMAKE_COMMAND} -E make_directory ${SHARD_RANK_REFERENCE_DIR})
set_tests_properties(rank_independence_reference_dir PROPERTIES LABELS "mpi"
                     FIXTURES_SETUP rank_reference_dir)
foreach(np 2 3 4)
  shard_mpi_environment(env ${np})
  add_test(NAME rank_independence_np${np}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                   $<TARGET_FILE:shard_regression_tests> --gtest_filter=RankIndependence.*)
  set_tests_properties(rank_independence_np${np} PROPERTIES LABELS "mpi"
                       ENVIRONMENT "${env};SHARD_RANK_REFERENCE_DIR=${SHARD_RANK_REFERENCE_DIR}"
                       PROCESSORS ${np} FIXTURES_REQUIRED rank_reference)
endforeach()

# Restarts are bit-for-bit on the same rank count, on one rank and on several.
foreach(np 1 2)
  shard_mpi_environment(env ${np})
  add_test(NAME restart_np${np}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                   $<TARGET_FILE:shard_regression_tests> --gtest_filter=Restart.*)
  set_tests_properties(restart_np${np} PROPERTIES LABELS "mpi" ENVIRONMENT "${env}"
                       PROCESSORS 2)
endforeach()

# The fragment tables of a run are written by rank 0 alone, on one rank and on several.
foreach(np 1 2)
  shard_mpi_environment(env ${np})
  add_test(NAME fragment_output_np${np}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                   $<TARGET_FILE:shard_regression_tests> --gtest_filter=FragmentOutput.*)
  set_tests_properties(fragment_output_np${np} PROPERTIES LABELS "mpi" ENVIRONMENT "${env}"
                       PROCESSORS 2)
endforeach()
