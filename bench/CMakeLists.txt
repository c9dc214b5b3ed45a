add_executable(grasp_contact_bench contact_bench.cpp)
target_include_directories(grasp_contact_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(grasp_contact_bench PRIVATE grasp::core benchmark::benchmark grasp_warnings)

# The sequencer on generated and bundled products; reuses the tests' product generators.
add_executable(grasp_plan_bench plan_bench.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/products.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/solids.cpp)
target_include_directories(grasp_plan_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(grasp_plan_bench PRIVATE GRASP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(grasp_plan_bench PRIVATE grasp::core benchmark::benchmark grasp_warnings)
