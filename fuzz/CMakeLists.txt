# libFuzzer targets (docs/robustness.md, "Fuzzing"): one per input format, through load_assembly
# as the CLI calls it, and one for the pipeline (OBJ -> contacts -> one plan step). Clang only;
# the whole tree is compiled with -fsanitize=fuzzer-no-link (top-level CMakeLists.txt) so that the
# fuzzer sees the coverage of our libraries. scripts/fuzz configures, builds and runs them.
set(GRASP_FUZZ_FORMATS obj stl ply gltf glb step iges brep grasp_json)
foreach(format IN LISTS GRASP_FUZZ_FORMATS)
  string(REPLACE "_" "." suffix "${format}")
  add_executable(grasp_fuzz_${format} load_fuzzer.cpp)
  target_compile_definitions(grasp_fuzz_${format} PRIVATE GRASP_FUZZ_SUFFIX=".${suffix}")
  target_include_directories(grasp_fuzz_${format} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(grasp_fuzz_${format} PRIVATE grasp::io grasp_warnings)
  target_link_options(grasp_fuzz_${format} PRIVATE -fsanitize=fuzzer)
  # The isolated readers' worker program (load_fuzzer.cpp): no libFuzzer in it. OBJ and PLY are
  # our own readers, fuzzed in process.
  if(NOT format STREQUAL "obj" AND NOT format STREQUAL "ply")
    add_executable(grasp_fuzz_worker_${format} load_fuzzer.cpp)
    target_compile_definitions(grasp_fuzz_worker_${format} PRIVATE GRASP_FUZZ_SUFFIX=".${suffix}"
                               GRASP_FUZZ_WORKER=1)
    target_include_directories(grasp_fuzz_worker_${format} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(grasp_fuzz_worker_${format} PRIVATE grasp::io grasp_warnings)
    add_dependencies(grasp_fuzz_${format} grasp_fuzz_worker_${format})
  endif()
endforeach()

# The parent's side of isolation, in process: the deserialiser and the header checks.
add_executable(grasp_fuzz_isolation isolation_fuzzer.cpp)
target_include_directories(grasp_fuzz_isolation PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(grasp_fuzz_isolation PRIVATE
                           GRASP_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/data/assemblies")
target_link_libraries(grasp_fuzz_isolation PRIVATE grasp::io grasp_warnings)
target_link_options(grasp_fuzz_isolation PRIVATE -fsanitize=fuzzer)

add_executable(grasp_fuzz_pipeline pipeline_fuzzer.cpp)
target_link_libraries(grasp_fuzz_pipeline PRIVATE grasp::core grasp_warnings)
target_link_options(grasp_fuzz_pipeline PRIVATE -fsanitize=fuzzer)

# The short fuzz runs of the test suite (label "fuzz"; docs/robustness.md): each target for
# GRASP_FUZZ_SECONDS on the seeds written from the committed test data by fuzz/make_seeds.py
# (the fixture), new inputs into a working corpus under the build tree. A crash, a sanitizer
# report, an input slower than 5 s or an allocation over 2 GiB fails the test and leaves the
# input in fuzz-findings/<target>/. Long runs: scripts/fuzz.
if(GRASP_BUILD_TESTS)
  set(GRASP_FUZZ_SECONDS 15 CACHE STRING "Seconds per target of the test suite's fuzz runs")
  set(seeds "${CMAKE_BINARY_DIR}/fuzz-seeds")
  add_test(NAME fuzz.seeds COMMAND ${GRASP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py
                                   ${seeds} --work ${CMAKE_BINARY_DIR}/fuzz-corpus
                                   --findings ${CMAKE_BINARY_DIR}/fuzz-findings)
  set_tests_properties(fuzz.seeds PROPERTIES FIXTURES_SETUP fuzz_seeds LABELS fuzz)
  foreach(target IN LISTS GRASP_FUZZ_FORMATS ITEMS isolation pipeline)
    add_test(NAME fuzz.${target}
             COMMAND grasp_fuzz_${target} ${CMAKE_BINARY_DIR}/fuzz-corpus/${target}
                     ${seeds}/${target} -max_total_time=${GRASP_FUZZ_SECONDS} -timeout=5
                     -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len=65536
                     -print_final_stats=1
                     -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz-findings/${target}/)
    set_tests_properties(fuzz.${target} PROPERTIES
      WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz-findings/${target}
      FIXTURES_REQUIRED fuzz_seeds LABELS fuzz TIMEOUT 300
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1:handle_abort=1")
  endforeach()
  # A worker that cannot run (here: a program that does not exist) dies on every input; the
  # fuzzer must say so and fail, not pass every input as contained (or die of SIGPIPE).
  add_test(NAME fuzz.broken_worker
           COMMAND grasp_fuzz_step ${seeds}/step -runs=400 -timeout=5 -max_len=65536
                   -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz-findings/)
  set_tests_properties(fuzz.broken_worker PROPERTIES
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz-findings
    FIXTURES_REQUIRED fuzz_seeds LABELS fuzz TIMEOUT 120
    ENVIRONMENT "GRASP_FUZZ_WORKER_PROGRAM=/nonexistent/grasp_fuzz_worker;ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1:handle_abort=1"
    PASS_REGULAR_EXPRESSION "the worker died on 200 inputs in a row: it is broken")
endif()
