add_executable(grasp_contact_bench contact_bench.cpp)
target_include_directories(grasp_contact_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(grasp_contact_bench PRIVATE grasp::core benchmark::benchmark grasp_warnings)
