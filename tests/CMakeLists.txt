# Test programs mirror the source tree; data paths come from CMake (never the working directory).
include(GoogleTest)

set(GRASP_TEST_DEFS
  GRASP_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  GRASP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  GRASP_CLI="$<TARGET_FILE:grasp>")

add_library(grasp_test_support STATIC
  support/shapes.cpp
  support/solids.cpp
  support/voxels.cpp
  support/products.cpp
  support/motion_check.cpp
  support/cad_files.cpp
  support/broken_faces.cpp
  support/soup.cpp
)
target_include_directories(grasp_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grasp_test_support PUBLIC grasp::core GTest::gtest)
target_compile_definitions(grasp_test_support PUBLIC ${GRASP_TEST_DEFS})
# support/cad_files.cpp writes STEP and BREP files through OpenCASCADE; its header does not
# expose OpenCASCADE types. support/broken_faces.h does: its users add OpenCASCADE themselves.
target_include_directories(grasp_test_support SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(grasp_test_support PRIVATE TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep
                      TKPrim TKTopAlgo TKMesh TKXSBase TKSTEP TKXCAF TKXDESTEP TKLCAF TKCAF)

function(grasp_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE grasp_test_support GTest::gtest_main grasp_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

grasp_test(grasp_geom_tests
  geom/mesh_test.cpp
  geom/bvh_test.cpp
  geom/polygon2_test.cpp
  geom/distance_test.cpp
  model/part_set_test.cpp
  model/twist_test.cpp
  model/motion_test.cpp
  model/assembly_test.cpp
)
grasp_test(grasp_blocking_tests
  blocking/blocking_graph_test.cpp
  blocking/ndbg_test.cpp
)
target_link_libraries(grasp_blocking_tests PRIVATE grasp::blocking gmpxx gmp)
grasp_test(grasp_extended_tests
  extended/extended_ndbg_test.cpp
  extended/extended_voxel_test.cpp
  extended/extended_examples_test.cpp
)
target_link_libraries(grasp_extended_tests PRIVATE grasp::extended)
grasp_test(grasp_io_tests
  io/mesh_reader_test.cpp
  io/curved_facets_test.cpp
  io/occt_reader_test.cpp
  io/occt_bodies_test.cpp
  io/grasp_json_test.cpp
  io/step_export_test.cpp
  io/occt_mesh_recovery_test.cpp
  io/occt_freeform_test.cpp
  io/precheck_test.cpp
  io/ply_reader_test.cpp
  io/isolation_test.cpp
)
# occt_mesh_recovery_test.cpp builds broken B-rep solids in memory, reads STEP and meshes them
# itself; occt_freeform_test.cpp converts exact solids to B-splines (BRepBuilderAPI_NurbsConvert).
target_include_directories(grasp_io_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(grasp_io_tests PRIVATE TKernel TKMath TKG3d TKBRep TKPrim TKTopAlgo TKXSBase
                      TKSTEP)
grasp_test(grasp_contact_tests
  contact/planar_test.cpp
  contact/curved_test.cpp
  contact/polyhedral_test.cpp
  contact/voxel_test.cpp
  contact/interference_test.cpp
  contact/symmetry_test.cpp
  contact/examples_test.cpp
  contact/csg_contacts_test.cpp
  contact/clearance_test.cpp
  contact/ball_contact_test.cpp
  contact/tolerance_test.cpp
  contact/faceted_fit_test.cpp
  contact/stl_twins_test.cpp
  contact/cosmetic_twins_test.cpp
)
# cosmetic_twins_test.cpp edits a bundled product's JSON to draw its tapped holes at the tap drill.
target_link_libraries(grasp_contact_tests PRIVATE nlohmann_json::nlohmann_json)
# Mesh files as surface modellers write them: repair on load and the inside test it feeds.
grasp_test(grasp_mesh_repair_tests
  io/mesh_repair_test.cpp
  contact/soup_interference_test.cpp
)
grasp_test(grasp_report_tests
  report/plan_report_test.cpp
  report/animation_test.cpp
  report/plan_words_examples_test.cpp
  report/html_report_test.cpp
)
target_link_libraries(grasp_report_tests PRIVATE grasp::report_html)
grasp_test(grasp_cli_tests
  apps/cli_test.cpp
)
add_dependencies(grasp_cli_tests grasp)
# Damaged input through the CLI (docs/robustness.md): the files kept from crashes and hangs, and
# corrupted copies of every bundled example (Release only: some 2800 runs of the program).
if(NOT GRASP_SANITIZE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_executable(grasp_damaged_input_tests apps/damaged_input_test.cpp)
  target_link_libraries(grasp_damaged_input_tests PRIVATE grasp_test_support GTest::gtest_main
                        grasp_warnings)
  gtest_discover_tests(grasp_damaged_input_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1500)
  target_compile_definitions(grasp_damaged_input_tests PRIVATE
                             GRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             GRASP_FAILURES_DIR="${CMAKE_CURRENT_BINARY_DIR}/corrupted-failures")
  add_dependencies(grasp_damaged_input_tests grasp)
endif()
# Still images (docs/render.md): the rasteriser and PNG files against expectations worked out by
# hand, and `grasp render` itself.
find_package(ZLIB REQUIRED)
grasp_test(grasp_render_tests
  render/raster_test.cpp
  render/png_test.cpp
  render/render_cli_test.cpp
)
target_link_libraries(grasp_render_tests PRIVATE grasp::render ZLIB::ZLIB)
add_dependencies(grasp_render_tests grasp)
# The README's pictures (docs/images/) re-rendered by scripts/render-examples and compared with
# the committed ones; Release only, as the sanitizers slow the rendering down many times.
if(NOT GRASP_SANITIZE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  grasp_test(grasp_render_examples_tests render/examples_test.cpp)
  target_link_libraries(grasp_render_examples_tests PRIVATE grasp::render)
  target_compile_definitions(grasp_render_examples_tests PRIVATE
                             GRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(grasp_render_examples_tests grasp)
endif()

foreach(module motion sweep plan)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(web)
