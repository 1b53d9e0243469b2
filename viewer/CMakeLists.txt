# holorecon_viewer: window, renderer and camera (the camera now; GL next).
add_library(holorecon_viewer STATIC camera.cpp)
target_include_directories(holorecon_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(holorecon_viewer PRIVATE ${HOLORECON_WARNINGS})
target_link_libraries(holorecon_viewer PUBLIC holorecon_core)

# The holorecon program: headless subcommands today, the editor window later.
add_executable(holorecon
  main.cpp
  cli/help_text.cpp
  cli/run_command.cpp
  cli/synth_command.cpp
)
target_include_directories(holorecon PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(holorecon PRIVATE ${HOLORECON_WARNINGS})
target_link_libraries(holorecon PRIVATE holorecon_core holorecon_viewer holorecon_panels CLI11::CLI11)
set_target_properties(holorecon PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
