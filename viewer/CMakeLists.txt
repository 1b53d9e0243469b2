# holorecon_viewer: camera, scenes built from the pipeline, the OpenGL
# renderer (shaders embedded from shaders/) and the offscreen context.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

file(GLOB HOLORECON_SHADERS ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.frag)
set(HOLORECON_SHADER_CPP ${CMAKE_BINARY_DIR}/generated/shader_sources.cpp)
add_custom_command(
  OUTPUT ${HOLORECON_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${CMAKE_SOURCE_DIR}/shaders -DOUT=${HOLORECON_SHADER_CPP}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${HOLORECON_SHADERS} ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders/")

add_library(holorecon_viewer STATIC
  camera.cpp
  scene/scene.cpp
  scene/scene_builder.cpp
  render/gl_api.cpp
  render/osmesa_context.cpp
  render/renderer.cpp
  render/png_io.cpp
  render/snapshot.cpp
  ${HOLORECON_SHADER_CPP}
)
target_include_directories(holorecon_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(holorecon_viewer PRIVATE ${HOLORECON_WARNINGS})
target_link_libraries(holorecon_viewer PUBLIC holorecon_core PRIVATE PkgConfig::OSMESA PkgConfig::STB)

# The holorecon program: headless subcommands today, the editor window later.
add_executable(holorecon
  main.cpp
  cli/help_text.cpp
  cli/run_command.cpp
  cli/synth_command.cpp
  cli/snapshot_command.cpp
)
target_include_directories(holorecon PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(holorecon PRIVATE ${HOLORECON_WARNINGS})
target_link_libraries(holorecon PRIVATE holorecon_core holorecon_viewer holorecon_panels CLI11::CLI11)
set_target_properties(holorecon PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
