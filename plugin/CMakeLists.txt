# One library per layer, so the data flows one way:
#   rotordrop_model (XML -> plain structs) -> rotordrop (Simbody plugin)
#   rotordrop_model -> rotordrop_direct (independent formulation, no Simbody)
#   rotordrop_direct -> rotordrop: the plugin's modes (SimbodyModes.h) are
#     classified by the direct layer's modal analysis, its closed-loop poles
#     (SimbodyClosedLoopPoles.h) by ClosedLoopPoles.h (never its formulation)
#   trajectory + model -> rotordrop_analysis (metrics, plots)
# Sources are globbed per layer so that each layer owns its own folder.

function(rotordrop_layer target folder)
  file(GLOB_RECURSE layer_sources CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/src/${folder}/*.cpp)
  list(APPEND layer_sources ${ARGN})
  add_library(${target} ${layer_sources})
  add_library(rotordrop::${target} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# The lists of the element kinds declared beside their elements
# (rotordrop/model/RegisteredElements.h), one per layer.
include(${PROJECT_SOURCE_DIR}/cmake/RegisteredElements.cmake)
set(registered_lists_dir ${CMAKE_CURRENT_BINARY_DIR}/registered_elements)
rotordrop_registered_element_lists(${CMAKE_CURRENT_SOURCE_DIR} ${registered_lists_dir})

file(GLOB trajectory_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/trajectory/*.cpp)
rotordrop_layer(rotordrop_model model ${trajectory_sources}
                ${registered_lists_dir}/RegisteredElementSchemas.cpp)
target_link_libraries(rotordrop_model PRIVATE tinyxml2::tinyxml2)
# The version results files record (trajectory.csv, summary.json).
target_compile_definitions(rotordrop_model PRIVATE ROTORDROP_PROJECT_VERSION="${PROJECT_VERSION}")

rotordrop_layer(rotordrop simbody ${registered_lists_dir}/RegisteredSimbodyElements.cpp)
target_include_directories(rotordrop PUBLIC
  $<BUILD_INTERFACE:${Simbody_INCLUDE_DIR}>)
# Eigen: the linearisation (SimbodyLinearization.h) returns its matrices.
target_link_libraries(rotordrop PUBLIC rotordrop_model rotordrop_direct ${Simbody_LIBRARIES} Eigen3::Eigen)
rotordrop_match_simbody_ndebug(rotordrop)
# rotordrop/simbody/SimbodyBuildFlavour.h: every public header of the plugin
# refuses to compile in a translation unit whose NDEBUG differs from Simbody's.
set(ROTORDROP_SIMBODY_NDEBUG_VALUE 0)
if(ROTORDROP_SIMBODY_NDEBUG)
  set(ROTORDROP_SIMBODY_NDEBUG_VALUE 1)
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/SimbodyBuildFlavour.h.in
               ${ROTORDROP_GENERATED_INCLUDE_DIR}/rotordrop/simbody/SimbodyBuildFlavour.h @ONLY)
target_include_directories(rotordrop PUBLIC $<BUILD_INTERFACE:${ROTORDROP_GENERATED_INCLUDE_DIR}>)
install(FILES ${ROTORDROP_GENERATED_INCLUDE_DIR}/rotordrop/simbody/SimbodyBuildFlavour.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotordrop/simbody)

rotordrop_layer(rotordrop_direct direct ${registered_lists_dir}/RegisteredDirectElements.cpp)
# The generated list declares the makers with the factory's set-up (a private header).
target_include_directories(rotordrop_direct PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/direct)
target_link_libraries(rotordrop_direct PUBLIC rotordrop_model Eigen3::Eigen)
# Balancing before eigenvalues (BalancedEigenvalues.h) is LAPACK's dgebal;
# LAPACK comes with Simbody's package (libsimbody-dev depends on liblapack-dev).
find_package(LAPACK REQUIRED)
target_link_libraries(rotordrop_direct PRIVATE LAPACK::LAPACK)

rotordrop_layer(rotordrop_analysis analysis)
# The modes' results and figures (ModalResults.h) take the direct layer's modal types.
target_link_libraries(rotordrop_analysis PUBLIC rotordrop_model rotordrop_direct Eigen3::Eigen)
# summary.json is written and read with nlohmann-json. No public header
# includes it, so the installed package does not need it (BUILD_INTERFACE);
# inside the build the app and the tests get it through this target.
target_link_libraries(rotordrop_analysis PUBLIC $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# summary.json records the version and git revision of the build from the
# generated rotordrop/Version.h; only RunSummary.cpp includes it. Linking the
# target also makes the library build after the header is brought up to date.
target_link_libraries(rotordrop_analysis PRIVATE rotordrop_version)
# The ParaView time series (VtkTimeSeries.h) is written with tinyxml2.
target_link_libraries(rotordrop_analysis PRIVATE tinyxml2::tinyxml2)

# Design studies (sweeps, ensembles, design maps): after every other layer,
# as a study runs both engines and reads their metrics. Used by the app only,
# so it is not part of the installed package.
find_package(Threads REQUIRED)
rotordrop_layer(rotordrop_study study)
target_link_libraries(rotordrop_study PUBLIC rotordrop_model rotordrop_direct rotordrop rotordrop_analysis)
target_link_libraries(rotordrop_study PRIVATE tinyxml2::tinyxml2 Threads::Threads)
# Studies across machines (MpiStudyRunner.h): optional, with Debian's OpenMPI
# (libopenmpi-dev). Without it `study` runs on the threads of one machine.
option(ROTORDROP_WITH_MPI "Build the MPI study runner if MPI is found" ON)
if(ROTORDROP_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(ROTORDROP_WITH_MPI AND MPI_CXX_FOUND)
  target_sources(rotordrop_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/study_mpi/MpiStudyRunner.cpp)
  target_link_libraries(rotordrop_study PUBLIC MPI::MPI_CXX)
  target_compile_definitions(rotordrop_study PUBLIC ROTORDROP_WITH_MPI=1)
  message(STATUS "MPI found: 'rotordrop study' can run under mpirun")
else()
  message(STATUS "MPI not built (libopenmpi-dev): 'rotordrop study' runs on threads only")
endif()

install(TARGETS rotordrop_model rotordrop rotordrop_direct rotordrop_analysis
        EXPORT rotordropTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/rotordrop DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

include(CMakePackageConfigHelpers)
set(ROTORDROP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rotordrop)
install(EXPORT rotordropTargets NAMESPACE rotordrop:: DESTINATION ${ROTORDROP_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rotordropConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/rotordropConfig.cmake
  INSTALL_DESTINATION ${ROTORDROP_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rotordropConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rotordropConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/rotordropConfigVersion.cmake
        DESTINATION ${ROTORDROP_CMAKE_DIR})
