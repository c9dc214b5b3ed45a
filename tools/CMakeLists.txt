# Developer tools; their output is committed, so nothing at build or test time depends on them.

# Writes data/assemblies/{simple,crate}.step and the CAD test files under tests/data/occt/:
#   make_step_examples ${PROJECT_SOURCE_DIR}/data/assemblies ${PROJECT_SOURCE_DIR}/tests/data/occt
add_executable(make_step_examples make_step_examples.cpp)
target_include_directories(make_step_examples SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(make_step_examples PRIVATE grasp_warnings
  TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKBO TKBool
  TKShHealing TKXSBase TKSTEP TKSTEPBase TKSTEPAttr TKSTEP209 TKIGES TKXCAF TKXDESTEP TKXDEIGES
  TKLCAF TKCAF TKCDF)

# Writes a .grasp.json as STEP (tools/models/export-step runs it on the example products):
#   export_step data/assemblies/doorbell.grasp.json data/assemblies/doorbell.step
add_executable(export_step export_step.cpp)
target_link_libraries(export_step PRIVATE grasp::io grasp_warnings)
