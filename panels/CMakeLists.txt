# holorecon_panels: ImGui panels. They read core state and return edits; no GL.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(holorecon_panels STATIC
  param_panel.cpp
  panel_model.cpp
  plan_evidence.cpp
  editor_panels.cpp
  panel_docking.cpp
  panel_widgets.cpp
  pipeline_window.cpp
  params_window.cpp
  segments_window.cpp
  objects_window.cpp
  stats_window.cpp
  legend_window.cpp
  open_window.cpp
  help_window.cpp
  shortcuts.cpp
  session_dialogs.cpp
  editor/pipeline_worker.cpp
  editor/editor.cpp
  editor/session.cpp
  editor/edit_journal.cpp
  editor/state_dir.cpp
  editor/known_sessions.cpp
  editor/script.cpp
  editor/script_syntax.cpp
  editor/script_writes.cpp
)
target_include_directories(holorecon_panels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(holorecon_panels PRIVATE ${HOLORECON_WARNINGS})
target_link_libraries(holorecon_panels PUBLIC holorecon_core PkgConfig::IMGUI PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
