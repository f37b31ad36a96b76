# The include graph between the folders of include/ompl_dirt and src has no cycle (label layering), and the check
# itself finds a cycle in a deliberately cyclic fixture and none in an acyclic one.
set(check ${CMAKE_CURRENT_LIST_DIR}/CheckIncludeCycles.cmake)
add_test(NAME layering_no_include_cycle COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${check})
add_test(NAME layering_check_finds_cycle
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_LIST_DIR}/cyclic -P ${check})
add_test(NAME layering_check_accepts_acyclic
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_LIST_DIR}/acyclic -P ${check})
# A FATAL_ERROR fails the script; WILL_FAIL alone would also pass on a crash, so the message is checked too.
set_tests_properties(layering_check_finds_cycle PROPERTIES WILL_FAIL TRUE)
add_test(NAME layering_check_names_cycle
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_LIST_DIR}/cyclic -P ${check})
string(CONCAT names_cycle "include cycle between folders: alpha -> beta -> gamma -> alpha"
              ".*alpha -> beta: include/ompl_dirt/alpha/Alpha.h"
              ".*beta -> gamma: src/beta/Beta.cpp"
              ".*gamma -> alpha: include/ompl_dirt/gamma/Gamma.h")
set_tests_properties(layering_check_names_cycle PROPERTIES PASS_REGULAR_EXPRESSION "${names_cycle}")
set_tests_properties(layering_check_accepts_acyclic PROPERTIES PASS_REGULAR_EXPRESSION
    "include graph: 3 folders, 3 edges between them, no cycle")
set_tests_properties(layering_no_include_cycle layering_check_finds_cycle layering_check_names_cycle
                     layering_check_accepts_acyclic PROPERTIES LABELS layering)
