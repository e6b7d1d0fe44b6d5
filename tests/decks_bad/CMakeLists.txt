# Malformed decks: each must make `shard --check` exit with code 2 and report the line and the
# message given in the deck's first line ("# expect: LINE: substring").
file(GLOB SHARD_BAD_DECKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.toml)
list(SORT SHARD_BAD_DECKS)
foreach(deck IN LISTS SHARD_BAD_DECKS)
  get_filename_component(name ${deck} NAME_WE)
  add_test(NAME deck_bad.${name}
           COMMAND ${CMAKE_COMMAND} -DSHARD=$<TARGET_FILE:shard> -DDECK=${deck}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_deck.cmake)
  set_tests_properties(deck_bad.${name} PROPERTIES LABELS decks)
endforeach()

# The example deck must be accepted.
add_test(NAME deck_good.minimal
         COMMAND ${CMAKE_COMMAND} -DSHARD=$<TARGET_FILE:shard>
                 -DDECK=${PROJECT_SOURCE_DIR}/inputs/examples/minimal.toml -DEXPECT_OK=ON
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_deck.cmake)
set_tests_properties(deck_good.minimal PROPERTIES LABELS decks)

# The README shows the example deck as it is.
add_test(NAME deck_good.readme_shows_minimal
         COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -DDECK=${PROJECT_SOURCE_DIR}/inputs/examples/minimal.toml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_deck.cmake)
set_tests_properties(deck_good.readme_shows_minimal PROPERTIES LABELS decks)
