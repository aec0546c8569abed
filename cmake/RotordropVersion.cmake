# rotordrop::version: a header-only target with the generated
# rotordrop/Version.h (rotordrop::versionString(), rotordrop::gitRevision()).
# The revision is re-read on every build, not only at configure time, so a
# build never reports the revision of an older commit.
find_package(Git QUIET)
set(ROTORDROP_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/generated)
set(ROTORDROP_VERSION_HEADER ${ROTORDROP_GENERATED_INCLUDE_DIR}/rotordrop/Version.h)
set(ROTORDROP_VERSION_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/GenerateVersionHeader.cmake)
set(rotordrop_version_args
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DVERSION=${PROJECT_VERSION}
  -DTEMPLATE=${CMAKE_CURRENT_LIST_DIR}/Version.h.in
  -DOUTPUT=${ROTORDROP_VERSION_HEADER}
  -DGIT_EXECUTABLE=${GIT_EXECUTABLE})
# Once now, so that the header exists for the first build and for IDEs.
execute_process(COMMAND ${CMAKE_COMMAND} ${rotordrop_version_args} -P ${ROTORDROP_VERSION_SCRIPT})
add_custom_target(rotordrop_version_header ALL
  COMMAND ${CMAKE_COMMAND} ${rotordrop_version_args} -P ${ROTORDROP_VERSION_SCRIPT}
  BYPRODUCTS ${ROTORDROP_VERSION_HEADER}
  COMMENT "Checking the git revision for rotordrop/Version.h"
  VERBATIM)

add_library(rotordrop_version INTERFACE)
add_library(rotordrop::version ALIAS rotordrop_version)
set_target_properties(rotordrop_version PROPERTIES EXPORT_NAME version)
target_include_directories(rotordrop_version INTERFACE
  $<BUILD_INTERFACE:${ROTORDROP_GENERATED_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Followed transitively: whatever links rotordrop::version builds after the
# header is up to date.
add_dependencies(rotordrop_version rotordrop_version_header)
# Exported with the plugin so that a plugin library may link it later.
install(TARGETS rotordrop_version EXPORT rotordropTargets)
install(FILES ${ROTORDROP_VERSION_HEADER} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotordrop)
