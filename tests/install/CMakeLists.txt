# Installs rotordrop into a scratch prefix and builds and runs a user's project
# against it with find_package(rotordrop), as someone extending the plugin would.
#
# In the sanitizer build (ROTORDROP_SANITIZE) the installed static libraries
# are instrumented, so the consumer, itself compiled with clean flags like any
# user's project, links the ASan/UBSan runtime; it then runs under the same
# checks as the other tests.
set(consumer_link_flags "")
if(ROTORDROP_SANITIZE)
  set(consumer_link_flags "-fsanitize=address,undefined")
endif()
add_test(NAME InstalledPackage.ConsumerBuildsAndRuns
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/installed_package_consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -DCONSUMER_LINK_FLAGS=${consumer_link_flags}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/BuildConsumer.cmake)
set_tests_properties(InstalledPackage.ConsumerBuildsAndRuns PROPERTIES TIMEOUT 600)
