# Installs rotordrop into a scratch prefix and builds and runs a user's project
# against it with find_package(rotordrop), as someone extending the plugin would.
add_test(NAME InstalledPackage.ConsumerBuildsAndRuns
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/installed_package_consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -P ${CMAKE_CURRENT_SOURCE_DIR}/BuildConsumer.cmake)
set_tests_properties(InstalledPackage.ConsumerBuildsAndRuns PROPERTIES TIMEOUT 600)
