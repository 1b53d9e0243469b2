# holorecon_core: data, import, synthetic rooms, the stage framework and the
# stages. No GL and no UI library. PCL and CGAL are private: their headers are
# included only by the .cpp files that need them.
# holorecon_readers: everything that reads a user's file (scans, params and
# JSON), with no PCL, CGAL or GL: fast to build, and what the fuzz harnesses
# (tests/fuzz, HOLORECON_FUZZ) exercise on their own.
add_library(holorecon_readers STATIC
  formats.cpp
  params.cpp
  params_json.cpp
  import/import.cpp
  import/file_buffer.cpp
  import/obj_reader.cpp
  import/room_reader.cpp
  import/ply_reader.cpp
  import/pcd_reader.cpp
  import/lzf.cpp
  import/scan_frame_guess.cpp
  io/json_file.cpp
  io/read_file.cpp
  pipeline_inputs.cpp
  decisions_json.cpp
  ids.cpp
  layout/layout_edits_json.cpp
)
target_include_directories(holorecon_readers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(holorecon_readers PRIVATE ${HOLORECON_WARNINGS})
target_link_libraries(holorecon_readers PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
if(HOLORECON_FUZZ)
  return()  # the fuzz build needs only the readers
endif()

# Every stage is its own files in stages/: adding one does not touch this list.
file(GLOB HOLORECON_STAGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stages/*.cpp)
add_library(holorecon_core STATIC
  ${HOLORECON_STAGE_SOURCES}
  geometry.cpp
  pipeline.cpp
  plane_fit.cpp
  voxel_grid.cpp
  report.cpp
  segment.cpp
  colours.cpp
  display.cpp
  io/atomic_file.cpp
  io/append_file.cpp
  io/ply_writer.cpp
  io/output_files.cpp
  io/output_folder.cpp
  io/output_guard.cpp
  synth/synth_room.cpp
  synth/synth_layout.cpp
  synth/synth_surfaces.cpp
  synth/synth_io.cpp
  polygon2d.cpp
  label_layout.cpp
  mesh/triangulate.cpp
  mesh/concave_outline.cpp
  mesh/room_prism.cpp
  mesh/room_frame.cpp
  layout/layout_lines.cpp
  layout/min_cut.cpp
  layout/room_cells.cpp
  layout/cell_moves.cpp
  layout/cell_mouths.cpp
  layout/cell_raster.cpp
  layout/cell_sight.cpp
  layout/room_shape.cpp
  layout/short_walls.cpp
  layout/openings.cpp
  layout/apply_layout_edits.cpp
  layout/plan_snap.cpp
  registration/scan_alignment.cpp
  mesh/mesh_ops.cpp
  mesh/poisson_module.cpp
  mesh/mesh_check.cpp
  mesh/polyfit_shell.cpp
  export/export.cpp
  export/glb_writer.cpp
  export/floor_plan.cpp
  export/bim_model.cpp
  export/bim_from_pipeline.cpp
  export/ifc_file.cpp
  export/pipeline_exports.cpp
  modules/module_loader.cpp
  decisions.cpp
  id_check.cpp
  batch/batch_tasks.cpp
  batch/batch_summary_html.cpp
  batch/project_file.cpp
  batch/project_placement.cpp
  batch/storey.cpp
)
if(HOLORECON_SANITIZE)
  # CGAL's Arrangement_2 reaches its DCEL records through its own Halfedge and
  # Face classes, which UBSan's vptr check reports at every call (CGAL's
  # design, not a bug here); the check is off for the one file that uses it.
  # At this build's -O1, GCC also flags CGAL's Epic_converter pair
  # (-Wmaybe-uninitialized, CGAL's code).
  set_source_files_properties(layout/room_cells.cpp layout/cell_moves.cpp layout/cell_mouths.cpp PROPERTIES COMPILE_OPTIONS
                              "-fno-sanitize=vptr;-Wno-maybe-uninitialized")
endif()
# GCC's -Wmaybe-uninitialized fires inside PCL's plane-model templates (Eigen's
# covariance in SampleConsensusModelPlane::optimizeModelCoefficients, PCL's
# code compiled here since PCL_NO_PRECOMPILE below): not our code.
# The same false positive in Boost Graph's edge iterators (Boykov-Kolmogorov, min_cut.cpp).
set_property(SOURCE stages/plane_ransac.cpp layout/min_cut.cpp APPEND PROPERTY COMPILE_OPTIONS
             -Wno-maybe-uninitialized)
# GCC's -Warray-bounds fires inside PCL's TransformationEstimation2D (an Eigen
# packet load of a 3-vector in its centroid code): not our code.
set_property(SOURCE registration/scan_alignment.cpp APPEND PROPERTY COMPILE_OPTIONS
             -Wno-array-bounds)
# NormalEstimationOMP is the one OpenMP loop; the flag stays off the rest.
find_package(OpenMP REQUIRED)
set_property(SOURCE stages/sample_stage.cpp APPEND PROPERTY COMPILE_OPTIONS ${OpenMP_CXX_FLAGS})
target_include_directories(holorecon_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(holorecon_core PRIVATE ${HOLORECON_WARNINGS})
# PCL's templates are compiled here (PCL_NO_PRECOMPILE: the headers bring
# their implementations), not taken from Debian's libpcl_* builds: loading
# those costs about 110 ms of relocations at every start (libpcl_features
# alone is 41 MB), libpcl_surface drags 30 VTK libraries in, and their
# outlier filter pays an OpenMP region per neighbour query. Only libpcl_common
# (console, PCLPointCloud2) and the libraries the templates call remain.
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)
find_library(LZ4_LIBRARY lz4 REQUIRED)
target_link_libraries(holorecon_core
  PUBLIC Eigen3::Eigen holorecon_readers
  PRIVATE nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF glpk CGAL::CGAL pcl_common
          ${QHULL_R_LIBRARY} ${LZ4_LIBRARY} ${OpenMP_CXX_LIBRARIES} Threads::Threads)
target_include_directories(holorecon_core SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(holorecon_core PRIVATE ${PCL_DEFINITIONS} PCL_NO_PRECOMPILE)

# The programs' operator new (large blocks on huge pages): an object library,
# so that each program links it (a replacement must be in the program).
add_library(holorecon_alloc OBJECT memory/huge_page_new.cpp)
target_compile_options(holorecon_alloc PRIVATE ${HOLORECON_WARNINGS})

# libholorecon_poisson.so: PCL's Poisson with Debian's libpcl_surface (and the
# VTK it needs), loaded by core/mesh/poisson_module.cpp on first use only.
add_library(holorecon_poisson MODULE mesh/poisson_module_entry.cpp)
target_include_directories(holorecon_poisson PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(holorecon_poisson SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_options(holorecon_poisson PRIVATE ${HOLORECON_WARNINGS})
target_link_libraries(holorecon_poisson PRIVATE pcl_surface pcl_common Eigen3::Eigen)
set_target_properties(holorecon_poisson PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                                                   CXX_VISIBILITY_PRESET hidden)
# libholorecon_plan.so: the floor-plan writers, cairo (SVG, PDF) and dxflib
# (DXF), loaded by core/export/floor_plan.cpp on first use only: cairo brings
# its font and X libraries, a few milliseconds at every start otherwise. The
# small helpers they use are compiled in (the module sees none of the program's).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET GLOBAL dxflib)
add_library(holorecon_plan MODULE export/plan_module_entry.cpp export/plan_cairo.cpp
            export/plan_dxf.cpp polygon2d.cpp label_layout.cpp io/atomic_file.cpp)
target_include_directories(holorecon_plan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(holorecon_plan PRIVATE ${HOLORECON_WARNINGS})
target_link_libraries(holorecon_plan PRIVATE PkgConfig::CAIRO PkgConfig::DXFLIB Eigen3::Eigen)
set_target_properties(holorecon_plan PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                                                CXX_VISIBILITY_PRESET hidden)
# libholorecon_ifc.so: the IFC writer, IFC++ (libifcplusplus-dev: a thousand
# IFC4 entity classes and their STEP writer), loaded by core/export/ifc_file.cpp
# when a run writes .ifc only.
find_library(IFCPP_LIBRARY IfcPlusPlus REQUIRED)
add_library(holorecon_ifc MODULE export/ifc_module_entry.cpp export/ifc_writer.cpp
            export/bim_model.cpp polygon2d.cpp io/atomic_file.cpp)
target_include_directories(holorecon_ifc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(holorecon_ifc PRIVATE ${HOLORECON_WARNINGS})
target_link_libraries(holorecon_ifc PRIVATE ${IFCPP_LIBRARY} Eigen3::Eigen)
set_target_properties(holorecon_ifc PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                                               CXX_VISIBILITY_PRESET hidden)
# Only the loader needs the build tree's path (where the tests find the modules).
set_property(SOURCE modules/module_loader.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             HOLORECON_MODULE_BUILD_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(holorecon_core PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(holorecon_core holorecon_poisson holorecon_plan holorecon_ifc)
