# libFuzzer harnesses (clang only), built by scripts/fuzz.sh with
# -DHOLORECON_FUZZ=ON: the readers library with ASan, UBSan and coverage
# instrumentation; each harness links libFuzzer's main.
foreach(name fuzz_obj fuzz_room fuzz_ply fuzz_pcd fuzz_json fuzz_decisions fuzz_script fuzz_session
             fuzz_layout_edits fuzz_apply_edits)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE holorecon_readers nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE ${HOLORECON_WARNINGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The script parser lives with the editor; its syntax file builds alone.
target_sources(fuzz_script PRIVATE ${CMAKE_SOURCE_DIR}/panels/editor/script_syntax.cpp)
target_include_directories(fuzz_script PRIVATE ${CMAKE_SOURCE_DIR}/panels)
# Layout edits applied to a room: the edit geometry, outside the readers.
target_sources(fuzz_apply_edits PRIVATE ${CMAKE_SOURCE_DIR}/core/layout/apply_layout_edits.cpp
  ${CMAKE_SOURCE_DIR}/core/polygon2d.cpp ${CMAKE_SOURCE_DIR}/core/ids.cpp)
# Sessions are read by the editor's session file, with the display names and
# a stand-in for the pipeline's stage and parameter tables (see that file).
# The autosave's journal of outline edits is read there too.
target_sources(fuzz_session PRIVATE ${CMAKE_SOURCE_DIR}/panels/editor/session.cpp
  ${CMAKE_SOURCE_DIR}/panels/editor/edit_journal.cpp ${CMAKE_SOURCE_DIR}/core/io/append_file.cpp
  ${CMAKE_SOURCE_DIR}/core/io/atomic_file.cpp ${CMAKE_SOURCE_DIR}/core/display.cpp
  pipeline_names_for_fuzz.cpp)
target_include_directories(fuzz_session PRIVATE ${CMAKE_SOURCE_DIR}/panels)
