# Installs the build into a scratch prefix, then configures, builds and runs the
# downstream example (examples/downstream) against it through find_package(mot3d).
add_test(NAME install.downstream_example_finds_and_uses_the_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/downstream -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream.cmake)
set_tests_properties(install.downstream_example_finds_and_uses_the_package PROPERTIES
  PASS_REGULAR_EXPRESSION "track_two_cars: 38 lines, identities 1 \\+ 1: ok" RESOURCE_LOCK build_tree TIMEOUT 300)
