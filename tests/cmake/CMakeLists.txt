# The build's own switches, configured for real (options_test.sh).
add_test(NAME cmake_backend_options
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/options_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(cmake_backend_options PROPERTIES LABELS "build" TIMEOUT 300)
