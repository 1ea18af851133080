# The installed tree: tools that run from anywhere, and find_package(futuretracks) from a
# consumer project (install_test.sh).
add_test(NAME install_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_consumer PROPERTIES LABELS "install" TIMEOUT 600)
