# Runs `shard -q` on the minimal example deck in a directory of its own and checks what it
# prints: the header and the summary stay, the progress lines go.
#
#   cmake -DSHARD=<path to shard> -DDECK=<deck.toml> -DWORK=<empty directory> -P check_quiet_run.cmake
if(NOT DEFINED SHARD OR NOT DEFINED DECK OR NOT DEFINED WORK)
  message(FATAL_ERROR "usage: cmake -DSHARD=<exe> -DDECK=<deck> -DWORK=<dir> -P ${CMAKE_CURRENT_LIST_FILE}")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${SHARD}" -q "${DECK}" WORKING_DIRECTORY "${WORK}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "shard -q exited with ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
foreach(expected "shard " "particles, 1D" "done: " "energy error")
  string(FIND "${out}" "${expected}" at)
  if(at LESS 0)
    message(FATAL_ERROR "shard -q did not print '${expected}'\nstdout: ${out}")
  endif()
endforeach()
string(REGEX MATCH "(^|\n)step +[0-9]" progress "${out}")
if(progress)
  message(FATAL_ERROR "shard -q printed progress lines\nstdout: ${out}")
endif()
