# The holorecon program. The window, renderer and camera will live here too.
add_executable(holorecon
  main.cpp
  cli/help_text.cpp
  cli/run_command.cpp
  cli/synth_command.cpp
)
target_include_directories(holorecon PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(holorecon PRIVATE ${HOLORECON_WARNINGS})
target_link_libraries(holorecon PRIVATE holorecon_core CLI11::CLI11)
set_target_properties(holorecon PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
