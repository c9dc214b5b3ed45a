add_executable(grasp_contact_bench contact_bench.cpp)
target_include_directories(grasp_contact_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(grasp_contact_bench PRIVATE grasp::core benchmark::benchmark grasp_warnings)

# The sequencer on generated and bundled products; reuses the tests' product generators.
add_executable(grasp_plan_bench plan_bench.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/products.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/voxels.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/solids.cpp)
target_include_directories(grasp_plan_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(grasp_plan_bench PRIVATE GRASP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(grasp_plan_bench PRIVATE grasp::core benchmark::benchmark grasp_warnings)

# The thesis-style table of the example products (Table 4.1, 6.5): a plain program with per-run
# deadlines; scripts/bench-products runs it.
add_executable(grasp_products_table products_table.cpp)
target_compile_definitions(grasp_products_table PRIVATE
  GRASP_DATA_DIR="${PROJECT_SOURCE_DIR}/data" GRASP_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_link_libraries(grasp_products_table PRIVATE grasp::core CLI11::CLI11 grasp_warnings)

# Loading the bundled STEP files in this process and in an isolated child (docs/robustness.md);
# scripts/bench-isolation prints the table.
add_executable(grasp_load_bench load_bench.cpp)
target_compile_definitions(grasp_load_bench PRIVATE GRASP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(grasp_load_bench PRIVATE grasp::core benchmark::benchmark grasp_warnings)

# Table 5.1 (thesis §5.8): the extended NDBG of random blocks; scripts/bench-extended prints it.
add_executable(grasp_extended_bench extended_bench.cpp)
target_link_libraries(grasp_extended_bench PRIVATE grasp::extended benchmark::benchmark grasp_warnings)
