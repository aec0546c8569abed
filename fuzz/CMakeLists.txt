# libFuzzer targets, built only with -DROTORDROP_BUILD_FUZZERS=ON and clang
# (scripts/run_fuzz.sh configures build-fuzz so). The model layer does not
# use Simbody, so the fuzzer compiles the sources of rotordrop_model (the
# model and trajectory layers, plugin/CMakeLists.txt) itself, instrumented,
# instead of linking the normally built library.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ROTORDROP_BUILD_FUZZERS needs clang (libFuzzer); configure with "
                      "-DCMAKE_CXX_COMPILER=clang++-14")
endif()

file(GLOB model_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/plugin/src/model/*.cpp
     ${PROJECT_SOURCE_DIR}/plugin/src/trajectory/*.cpp)
# The model layer's list of the kinds declared beside their elements
# (rotordrop/model/RegisteredElements.h), generated as for rotordrop_model.
include(${PROJECT_SOURCE_DIR}/cmake/RegisteredElements.cmake)
rotordrop_registered_element_lists(${PROJECT_SOURCE_DIR}/plugin
                                   ${CMAKE_CURRENT_BINARY_DIR}/registered_elements)
list(APPEND model_sources ${CMAKE_CURRENT_BINARY_DIR}/registered_elements/RegisteredElementSchemas.cpp)
add_executable(model_reader_fuzzer model_reader_fuzzer.cpp ${model_sources})
target_include_directories(model_reader_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/plugin/include)
target_compile_definitions(model_reader_fuzzer PRIVATE ROTORDROP_PROJECT_VERSION="${PROJECT_VERSION}")
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
               -fno-omit-frame-pointer -g -O1)
target_compile_options(model_reader_fuzzer PRIVATE ${fuzz_flags})
target_link_options(model_reader_fuzzer PRIVATE ${fuzz_flags})
target_link_libraries(model_reader_fuzzer PRIVATE tinyxml2::tinyxml2)
