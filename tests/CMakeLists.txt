find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB SHARD_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(shard_unit_tests ${SHARD_UNIT_TESTS})
target_link_libraries(shard_unit_tests PRIVATE shard_lib GTest::gtest GTest::gtest_main)
target_compile_definitions(shard_unit_tests PRIVATE
                           SHARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(shard_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# A test whose tool is not installed is registered all the same and reports itself skipped
# (exit 77), naming what is missing, so that a missing optional tool shows in ctest's summary.
function(shard_skipped_test name label reason)
  add_test(NAME ${name} COMMAND sh -c "echo 'skipped: ${reason}'; exit 77")
  set_tests_properties(${name} PROPERTIES LABELS ${label} SKIP_RETURN_CODE 77)
endfunction()

# The environment of a test under mpirun with `ranks` ranks: oversubscription allowed (the CI
# machine may have fewer cores than ranks), root allowed, and, only when the ranks outnumber
# the cores, waiting ranks yield their core (measured: 3 ranks on 2 cores twice as fast with
# the yield, 2 ranks on 2 cores 1.8 times slower).
cmake_host_system_information(RESULT SHARD_CORES QUERY NUMBER_OF_LOGICAL_CORES)
function(shard_mpi_environment out ranks)
  set(env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
      OMPI_MCA_rmaps_base_oversubscribe=1)
  if(ranks GREATER SHARD_CORES)
    list(APPEND env OMPI_MCA_mpi_yield_when_idle=1)
  endif()
  set(${out} "${env}" PARENT_SCOPE)
endfunction()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regression/CMakeLists.txt)
  add_subdirectory(regression)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/decks_bad/CMakeLists.txt)
  add_subdirectory(decks_bad)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/batch/CMakeLists.txt)
  add_subdirectory(batch)
endif()
add_subdirectory(solver)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/CMakeLists.txt)
  add_subdirectory(mpi)
endif()
