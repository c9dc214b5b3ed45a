# libFuzzer targets (docs/robustness.md, "Fuzzing"): one per input format, through load_assembly
# as the CLI calls it, and one for the pipeline (OBJ -> contacts -> one plan step). Clang only;
# the whole tree is compiled with -fsanitize=fuzzer-no-link (top-level CMakeLists.txt) so that the
# fuzzer sees the coverage of our libraries. scripts/fuzz configures, builds and runs them.
set(GRASP_FUZZ_FORMATS obj stl ply gltf glb step iges brep grasp_json)
foreach(format IN LISTS GRASP_FUZZ_FORMATS)
  string(REPLACE "_" "." suffix "${format}")
  add_executable(grasp_fuzz_${format} load_fuzzer.cpp)
  target_compile_definitions(grasp_fuzz_${format} PRIVATE GRASP_FUZZ_SUFFIX=".${suffix}")
  target_link_libraries(grasp_fuzz_${format} PRIVATE grasp::io grasp_warnings)
  target_link_options(grasp_fuzz_${format} PRIVATE -fsanitize=fuzzer)
endforeach()

add_executable(grasp_fuzz_pipeline pipeline_fuzzer.cpp)
target_link_libraries(grasp_fuzz_pipeline PRIVATE grasp::core grasp_warnings)
target_link_options(grasp_fuzz_pipeline PRIVATE -fsanitize=fuzzer)
