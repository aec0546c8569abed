# The rotordrop command: main.cpp dispatches to subcommands; each subcommand is
# one *Command.cpp file that registers itself, so commands stay independent.
file(GLOB rotordrop_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rotordrop/*.cpp)
add_executable(rotordrop_app ${rotordrop_app_sources})
set_target_properties(rotordrop_app PROPERTIES OUTPUT_NAME rotordrop)
target_compile_options(rotordrop_app PRIVATE -Wall -Wextra)
target_link_libraries(rotordrop_app PRIVATE rotordrop rotordrop_direct rotordrop_analysis)
install(TARGETS rotordrop_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
