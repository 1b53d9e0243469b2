# Google Benchmark: import and every stage on synthetic rooms of about 30 k,
# 300 k and 2 M triangles, with PCL's (and VTK's) way as the baseline.
find_package(benchmark REQUIRED)
find_package(VTK COMPONENTS IOGeometry REQUIRED)
add_executable(holorecon_bench bench_main.cpp bench_rooms.cpp bench_baselines.cpp bench_second_half.cpp bench_render.cpp bench_editor.cpp bench_export.cpp)
target_link_libraries(holorecon_bench PRIVATE holorecon_alloc holorecon_core benchmark::benchmark ${PCL_LIBRARIES} VTK::IOGeometry CGAL::CGAL holorecon_viewer holorecon_editor)
target_include_directories(holorecon_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_options(holorecon_bench PRIVATE ${HOLORECON_WARNINGS})

# The plain PCL way as a whole process, for scripts/bench-process.py.
find_package(PCL 1.10 REQUIRED COMPONENTS io)
add_executable(holorecon_pcl_way pcl_way.cpp)
target_link_libraries(holorecon_pcl_way PRIVATE ${PCL_LIBRARIES})
target_include_directories(holorecon_pcl_way SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_options(holorecon_pcl_way PRIVATE ${HOLORECON_WARNINGS})
set_target_properties(holorecon_pcl_way PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
