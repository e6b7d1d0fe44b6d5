# Runs `shard --check` on one deck and checks the outcome.
#
#   cmake -DSHARD=<path to shard> -DDECK=<deck.toml> -P check_bad_deck.cmake
#       The deck must be rejected: exit code exactly 2, and stderr must contain
#       "<DECK>:<LINE>:" and the message substring, both taken from the deck's first line,
#       which reads "# expect: <LINE>: <substring>".
#   cmake -DSHARD=<path to shard> -DDECK=<deck.toml> -DEXPECT_OK=ON -P check_bad_deck.cmake
#       The deck must be accepted: exit code 0.
if(NOT DEFINED SHARD OR NOT DEFINED DECK)
  message(FATAL_ERROR "usage: cmake -DSHARD=<exe> -DDECK=<deck> [-DEXPECT_OK=ON] -P ${CMAKE_CURRENT_LIST_FILE}")
endif()

execute_process(COMMAND "${SHARD}" --check "${DECK}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)

if(EXPECT_OK)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "expected ${DECK} to be accepted (exit 0), got exit ${rc}\n"
                        "stdout: ${out}\nstderr: ${err}")
  endif()
  return()
endif()

# The first line, read without list splitting (messages may contain ';' or brackets).
file(READ "${DECK}" text)
string(FIND "${text}" "\n" eol)
if(eol LESS 0)
  message(FATAL_ERROR "${DECK}: no newline after the '# expect:' line")
endif()
string(SUBSTRING "${text}" 0 ${eol} first)
# A deck may start with a byte-order mark (the deck that tests its message does).
string(FIND "${first}" "# expect: " at_expect)
if(at_expect GREATER 0 AND at_expect LESS 4)
  string(SUBSTRING "${first}" ${at_expect} -1 first)
endif()
string(REGEX MATCH "^# expect: ([0-9]+): (.+)$" matched "${first}")
if(NOT matched)
  message(FATAL_ERROR "${DECK}: first line must read '# expect: LINE: substring', got '${first}'")
endif()
set(line "${CMAKE_MATCH_1}")
string(LENGTH "# expect: ${line}: " prefix)
string(SUBSTRING "${first}" ${prefix} -1 substring)

if(NOT rc STREQUAL "2")
  message(FATAL_ERROR "expected exit code 2 for ${DECK}, got ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
set(where "${DECK}:${line}:")
string(FIND "${err}" "${where}" at_where)
if(at_where LESS 0)
  message(FATAL_ERROR "stderr does not contain '${where}'\nstderr: ${err}")
endif()
string(FIND "${err}" "${substring}" at_message)
if(at_message LESS 0)
  message(FATAL_ERROR "stderr does not contain '${substring}'\nstderr: ${err}")
endif()
