# libFuzzer harnesses (clang only), built by scripts/fuzz.sh with
# -DHOLORECON_FUZZ=ON: the readers library with ASan, UBSan and coverage
# instrumentation; each harness links libFuzzer's main.
foreach(name fuzz_obj fuzz_room fuzz_ply fuzz_pcd fuzz_json fuzz_decisions fuzz_script)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE holorecon_readers nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE ${HOLORECON_WARNINGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The script parser lives with the editor; its syntax file builds alone.
target_sources(fuzz_script PRIVATE ${CMAKE_SOURCE_DIR}/panels/editor/script_syntax.cpp)
target_include_directories(fuzz_script PRIVATE ${CMAKE_SOURCE_DIR}/panels)
