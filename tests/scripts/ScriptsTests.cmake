# The README's two commands share build/: the test command's configure must turn the tests back on after the demo's
# (label scripts; configures the project twice in a scratch directory, about half a minute).
add_test(NAME scripts_demo_then_tests_configure
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/DemoThenTestsConfigure.sh ${CMAKE_CURRENT_BINARY_DIR}/demo_then_tests)
set_tests_properties(scripts_demo_then_tests_configure PROPERTIES LABELS scripts TIMEOUT 300)
