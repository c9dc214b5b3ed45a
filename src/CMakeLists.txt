# One library per module (docs/design.md); sources listed explicitly.

add_library(grasp_geom
  geom/types.cpp
  geom/mesh.cpp
  geom/surface.cpp
  geom/bvh.cpp
  geom/polygon2.cpp
  geom/distance.cpp
)
target_include_directories(grasp_geom PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(grasp_geom PUBLIC Eigen3::Eigen PRIVATE grasp_warnings)
add_library(grasp::geom ALIAS grasp_geom)

add_library(grasp_model
  model/assembly.cpp
  model/part_set.cpp
  model/twist.cpp
  model/motion.cpp
  model/tolerances.cpp
)
target_link_libraries(grasp_model PUBLIC grasp::geom PRIVATE grasp_warnings)
add_library(grasp::model ALIAS grasp_model)

add_library(grasp_io
  io/load.cpp
  io/isolated_load.cpp
  io/serialise.cpp
  io/precheck.cpp
  io/ply_reader.cpp
  io/facets.cpp
  io/mesh_repair.cpp
  io/curved_facets.cpp
  io/mesh_reader.cpp
  io/occt_shape.cpp
  io/occt_reader.cpp
  io/csg.cpp
  io/grasp_json.cpp
  io/step_writer.cpp
)
target_include_directories(grasp_io PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(grasp_io SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(grasp_io
  PUBLIC grasp::model
  PRIVATE grasp_warnings assimp::assimp nlohmann_json::nlohmann_json
          TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKBO TKBool
          TKShHealing TKMesh TKXSBase TKSTEP TKSTEPBase TKSTEPAttr TKSTEP209 TKIGES TKXCAF
          TKXDESTEP TKXDEIGES TKLCAF TKCAF TKCDF TKV3d TKService)
add_library(grasp::io ALIAS grasp_io)

add_library(grasp_contact
  contact/connection_graph.cpp
  contact/complete_assembly.cpp
  contact/planar.cpp
  contact/curved.cpp
  contact/revolution.cpp
  contact/freeform.cpp
  contact/threads.cpp
  contact/polyhedral.cpp
  contact/constraints.cpp
  contact/interference.cpp
  contact/symmetry.cpp
)
target_include_directories(grasp_contact PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grasp_contact PUBLIC grasp::model PRIVATE grasp_warnings Threads::Threads)
add_library(grasp::contact ALIAS grasp_contact)

# Directional blocking graphs and their partitionings (thesis ch. 4).
add_library(grasp_blocking
  blocking/blocking_graph.cpp
  blocking/ndbg.cpp
)
target_link_libraries(grasp_blocking PUBLIC grasp::model PRIVATE grasp_warnings)
add_library(grasp::blocking ALIAS grasp_blocking)

# The sequencer's modules (thesis ch. 3), each with its own CMakeLists.txt.
add_subdirectory(motion)
add_subdirectory(sweep)
add_subdirectory(plan)
add_subdirectory(extended)

add_library(grasp_report
  report/detail/numbers.cpp
  report/connection_graph_report.cpp
  report/plan_report.cpp
  report/animation.cpp
)
target_include_directories(grasp_report PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grasp_report PUBLIC grasp::contact grasp::plan nlohmann_json::nlohmann_json
                      PRIVATE grasp_warnings)
add_library(grasp::report ALIAS grasp_report)

add_library(grasp_core INTERFACE)
target_link_libraries(grasp_core INTERFACE grasp::geom grasp::model grasp::io grasp::contact
                      grasp::blocking grasp::motion grasp::sweep grasp::plan grasp::report)
add_library(grasp::core ALIAS grasp_core)

# The HTML report: the viewer's script and style are bundled from web/ at build time
# (three.js from the committed npm lock file), so only the CLI and its tests wait for them.
add_library(grasp_report_html report/html_report.cpp)
target_include_directories(grasp_report_html PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grasp_report_html PUBLIC grasp::report PRIVATE grasp::render
                      grasp_report_assets grasp_warnings)
add_library(grasp::report_html ALIAS grasp_report_html)

# Still images without a GPU (docs/render.md): the software rasteriser and PNG files. Its
# fit_camera reads the ViewFrame struct of report/animation.h (a header-only use, no link).
find_package(ZLIB REQUIRED)
add_library(grasp_render
  render/raster.cpp
  render/png.cpp
)
target_link_libraries(grasp_render PUBLIC grasp::model PRIVATE grasp_warnings ZLIB::ZLIB)
add_library(grasp::render ALIAS grasp_render)
