# holorecon_panels: ImGui panels. They read core state and return edits; no GL.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(holorecon_panels STATIC param_panel.cpp)
target_include_directories(holorecon_panels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(holorecon_panels PRIVATE ${HOLORECON_WARNINGS})
target_link_libraries(holorecon_panels PUBLIC holorecon_core PkgConfig::IMGUI)
