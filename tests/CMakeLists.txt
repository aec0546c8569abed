# One GoogleTest executable per layer; each globs its own folder.
find_package(GTest REQUIRED)
include(GoogleTest)

set(ROTORDROP_MODELS_DIR ${PROJECT_SOURCE_DIR}/models)

function(rotordrop_test_suite name folder)
  file(GLOB suite_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT suite_sources)
    return()
  endif()
  add_executable(${name} ${suite_sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    ROTORDROP_MODELS_DIR="${ROTORDROP_MODELS_DIR}"
    ROTORDROP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ROTORDROP_BINARY_DIR="${PROJECT_BINARY_DIR}"
    ROTORDROP_APP="$<TARGET_FILE:rotordrop_app>")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The command-line tests of every suite run the rotordrop executable.
  add_dependencies(${name} rotordrop_app)
  # NO_PRETTY_VALUES: parameter values are structs, whose byte dumps would be
  # unreadable test names.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 600)
endfunction()

rotordrop_test_suite(test_model model rotordrop_model)
# White-box tests of the model layer's internal headers ("model/...", e.g.
# the member-count guard and the description lists), which are not installed.
target_include_directories(test_model PRIVATE ${PROJECT_SOURCE_DIR}/plugin/src)
rotordrop_test_suite(test_simbody simbody rotordrop Eigen3::Eigen)
rotordrop_test_suite(test_direct direct rotordrop_direct rotordrop rotordrop_analysis)
rotordrop_test_suite(test_analysis analysis rotordrop_analysis rotordrop)
rotordrop_test_suite(test_app app)
rotordrop_test_suite(test_study study rotordrop_study)
# app/SimbodyFlavourTest: the rotordrop executable of a second build against
# a Simbody of the other NDEBUG flavour (scripts/build_simbody_release.sh).
set(ROTORDROP_OTHER_FLAVOUR_APP "" CACHE FILEPATH
    "rotordrop executable built against the other Simbody flavour, for SimbodyFlavourTest (optional)")
target_compile_definitions(test_app PRIVATE ROTORDROP_OTHER_FLAVOUR_APP="${ROTORDROP_OTHER_FLAVOUR_APP}")
# The allocation tests (direct/AllocationTest, simbody/ForceAllocationTest)
# count through an interposed malloc: once per executable.
target_sources(test_direct PRIVATE common/AllocationCounter.cpp)
target_sources(test_simbody PRIVATE common/AllocationCounter.cpp)

add_subdirectory(install)
# The ParaView time series tests read the .vtp/.pvd files back with tinyxml2.
target_link_libraries(test_analysis PRIVATE tinyxml2::tinyxml2)
# The element kinds declared beside their elements (rotordrop/model/RegisteredElements.h):
# one file per kind, its laws in both engines, their agreement and its model file.
rotordrop_test_suite(test_elements elements rotordrop rotordrop_direct rotordrop_analysis)
