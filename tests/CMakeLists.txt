find_package(GTest REQUIRED)
include(GoogleTest)

# Real scans live beside the project in ../shared/data; tests that read them
# skip cleanly when it is absent.
get_filename_component(HOLORECON_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)

add_library(holorecon_testing STATIC testing/test_support.cpp testing/image_compare.cpp
            testing/outline_metrics.cpp testing/panel_layout.cpp testing/window_driver.cpp
            testing/item_goldens.cpp testing/real_scans.cpp)
target_include_directories(holorecon_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(holorecon_testing PUBLIC holorecon_core holorecon_viewer GTest::gtest nlohmann_json::nlohmann_json)
target_compile_definitions(holorecon_testing PUBLIC
  HOLORECON_SHARED_DIR="${HOLORECON_SHARED_DIR}"
  HOLORECON_BINARY="$<TARGET_FILE:holorecon>"
  HOLORECON_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HOLORECON_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
target_compile_options(holorecon_testing PRIVATE ${HOLORECON_WARNINGS})

# The IFC files read back with IFC++ (its STEP reader and Carve geometry
# converter), kept out of holorecon_testing: its headers are heavy.
find_library(IFCPP_LIBRARY IfcPlusPlus REQUIRED)
find_library(CARVE_LIBRARY carve REQUIRED)
add_library(holorecon_ifc_reading STATIC testing/ifc_reading.cpp)
target_include_directories(holorecon_ifc_reading PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(holorecon_ifc_reading PUBLIC ${IFCPP_LIBRARY} ${CARVE_LIBRARY})

function(holorecon_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE holorecon_testing GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE ${HOLORECON_WARNINGS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# Suites whose tests share one pipeline run per room: one ctest entry for the
# whole executable, so each room is generated and run once, not once per check.
function(holorecon_suite name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE holorecon_testing GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE ${HOLORECON_WARNINGS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900)
endfunction()

holorecon_test(test_import)
holorecon_test(test_params)
holorecon_test(test_geometry)
holorecon_test(test_room_cells)
holorecon_test(test_pipeline)
holorecon_test(test_synth)
holorecon_suite(test_stages)
holorecon_test(test_real_scans)
target_link_libraries(test_real_scans PRIVATE holorecon_ifc_reading)
holorecon_test(test_invariance)
holorecon_test(test_alignment)
holorecon_test(test_project)
add_dependencies(test_project holorecon)
holorecon_test(test_repeatability)
add_dependencies(test_alignment holorecon)
holorecon_test(test_io)
holorecon_test(test_viewer)
target_link_libraries(test_viewer PRIVATE holorecon_viewer holorecon_panels holorecon_editor)
holorecon_suite(test_shell)
holorecon_suite(test_layout)
holorecon_suite(test_render)
holorecon_test(test_editor)
target_link_libraries(test_editor PRIVATE holorecon_panels)
holorecon_test(test_stable_ids)
target_link_libraries(test_stable_ids PRIVATE holorecon_panels)
holorecon_test(test_gui)
add_dependencies(test_gui holorecon)
holorecon_test(test_gui_window)
add_dependencies(test_gui_window holorecon)
holorecon_test(test_gui_plan_window)
add_dependencies(test_gui_plan_window holorecon)
target_link_libraries(test_gui_plan_window PRIVATE holorecon_ifc_reading)
holorecon_test(test_batch)
add_dependencies(test_batch holorecon)
holorecon_test(test_ifc_export)
target_link_libraries(test_ifc_export PRIVATE holorecon_ifc_reading)
add_dependencies(test_ifc_export holorecon)
holorecon_test(test_objects)
holorecon_test(test_export)
holorecon_test(test_plan_export)
holorecon_test(test_layout_edits)
holorecon_test(test_plan_tools)
holorecon_test(test_shortcuts)
holorecon_test(test_mesh_check)
target_link_libraries(test_shortcuts PRIVATE holorecon_panels)
target_link_libraries(test_plan_tools PRIVATE holorecon_panels)
add_dependencies(test_layout_edits holorecon)
target_link_libraries(test_plan_export PRIVATE PkgConfig::DXFLIB)
add_dependencies(test_plan_export holorecon)
target_link_libraries(test_export PRIVATE TinyGLTF::TinyGLTF ${PCL_LIBRARIES})
target_include_directories(test_export SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
holorecon_test(test_robustness)
holorecon_test(test_readers)
target_link_libraries(test_readers PRIVATE ${PCL_LIBRARIES})
target_include_directories(test_readers SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
holorecon_test(test_cli)
add_dependencies(test_cli holorecon)
holorecon_test(test_output_safety)
add_dependencies(test_output_safety holorecon)
target_link_libraries(test_output_safety PRIVATE holorecon_panels)

add_subdirectory(bench)

# The code rule "short functions with one job": none over 60 lines in core,
# panels and viewer (scripts/check-function-length.py).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME FunctionLength
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check-function-length.py 60)

# Includes point one way, down the layers (scripts/check-layers.py, DEVELOPERS.md).
add_test(NAME Layers COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check-layers.py)

# Not a test: the layout's score on every annotated real scan, and the
# leave-one-out table (tests/tools/layout_score.cpp says how to run it).
add_executable(layout_score tools/layout_score.cpp)
target_link_libraries(layout_score PRIVATE holorecon_testing nlohmann_json::nlohmann_json)
target_compile_options(layout_score PRIVATE ${HOLORECON_WARNINGS})
