# Script mode (cmake -P): writes OUTPUT from TEMPLATE with VERSION and the git
# revision of SOURCE_DIR. configure_file leaves OUTPUT untouched when its
# content would not change, so running this on every build recompiles nothing
# unless the revision moved.
#   -DSOURCE_DIR=... -DVERSION=... -DTEMPLATE=... -DOUTPUT=... [-DGIT_EXECUTABLE=...]
foreach(required SOURCE_DIR VERSION TEMPLATE OUTPUT)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "GenerateVersionHeader.cmake: ${required} is not set")
  endif()
endforeach()
if(NOT GIT_EXECUTABLE)
  find_program(GIT_EXECUTABLE git)
endif()

set(ROTORDROP_VERSION "${VERSION}")
set(ROTORDROP_GIT_REVISION "unknown")
if(GIT_EXECUTABLE)
  # Only SOURCE_DIR's own checkout counts: a source archive unpacked inside
  # some other repository must not report that repository's revision.
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-parse --show-toplevel
                  OUTPUT_VARIABLE toplevel RESULT_VARIABLE toplevel_result
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(toplevel_result EQUAL 0)
    get_filename_component(toplevel "${toplevel}" REALPATH)
    get_filename_component(source "${SOURCE_DIR}" REALPATH)
    if(toplevel STREQUAL source)
      execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" describe --always --dirty
                      OUTPUT_VARIABLE revision RESULT_VARIABLE describe_result
                      OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      if(describe_result EQUAL 0 AND revision MATCHES "^[A-Za-z0-9._+-]+$")
        set(ROTORDROP_GIT_REVISION "${revision}")
      endif()
    endif()
  endif()
endif()
configure_file("${TEMPLATE}" "${OUTPUT}" @ONLY)
