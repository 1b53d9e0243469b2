# holorecon_viewer: camera, scenes built from the pipeline, the OpenGL
# renderer (shaders embedded from shaders/) and the offscreen context.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 REQUIRED)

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
  render/render_target.cpp
  render/png_io.cpp
  render/texture.cpp
  render/snapshot.cpp
  ${HOLORECON_SHADER_CPP}
)
target_include_directories(holorecon_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(holorecon_viewer PRIVATE ${HOLORECON_WARNINGS})
target_link_libraries(holorecon_viewer PUBLIC holorecon_core PRIVATE PkgConfig::OSMESA PkgConfig::STB)

# The editor: ImGui's GL3 and GLFW backends (built from Debian's sources), the
# app that draws viewport and panels, and the window / offscreen hosts.
add_library(holorecon_editor STATIC
  app/imgui_backend_opengl3.cpp
  app/imgui_backend_glfw.cpp
  app/editor_app.cpp
  app/editor_keys.cpp
  app/app_files.cpp
  app/scene_sync.cpp
  app/view_tools.cpp
  app/gui.cpp
  app/input_queue.cpp
  app/plan_view.cpp
  app/plan_view_draw.cpp
)
target_include_directories(holorecon_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(holorecon_editor PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_include_directories(holorecon_editor PRIVATE /usr/include/imgui/backends)
target_link_libraries(holorecon_editor PUBLIC holorecon_viewer holorecon_panels PkgConfig::IMGUI glfw PRIVATE nlohmann_json::nlohmann_json)
set_source_files_properties(app/imgui_backend_opengl3.cpp app/imgui_backend_glfw.cpp PROPERTIES COMPILE_OPTIONS "-w")

# The command line: run, synth and params, shared by both programs below.
add_library(holorecon_cli STATIC
  cli/program.cpp
  cli/help_text.cpp
  cli/exit_status.cpp
  cli/run_command.cpp
  cli/synth_command.cpp
  cli/align_command.cpp
  cli/batch_command.cpp
  cli/project_command.cpp
)
target_include_directories(holorecon_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(holorecon_cli PRIVATE ${HOLORECON_WARNINGS})
target_link_libraries(holorecon_cli PUBLIC holorecon_core CLI11::CLI11)

# holorecon-view: the editor, snapshot and `run --snapshots` (GL, OSMesa,
# GLFW, ImGui), and every other subcommand too.
add_executable(holorecon-view
  main.cpp
  cli/snapshot_command.cpp
)
target_include_directories(holorecon-view PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(holorecon-view PRIVATE ${HOLORECON_WARNINGS})
target_link_libraries(holorecon-view PRIVATE holorecon_alloc holorecon_cli holorecon_viewer holorecon_panels holorecon_editor)
set_target_properties(holorecon-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# holorecon: what users type. The headless subcommands run in it with no GL,
# window or UI library loaded; the rest is handed to holorecon-view beside it.
add_executable(holorecon
  cli/headless_main.cpp
  cli/view_program.cpp
  cli/snapshots_unavailable.cpp
)
target_include_directories(holorecon PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(holorecon PRIVATE ${HOLORECON_WARNINGS})
target_link_libraries(holorecon PRIVATE holorecon_alloc holorecon_cli)
set_target_properties(holorecon PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(holorecon holorecon-view)
