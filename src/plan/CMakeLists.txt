add_library(grasp_plan
  plan_request.cpp
  planning_context.cpp
  separability.cpp
  and_or_graph.cpp
  sequence_choice.cpp
  partitionings.cpp
  partition.cpp
  decomposer.cpp
  precedence.cpp
  linear.cpp
  precedence_file.cpp
  stability.cpp
  expand.cpp
  path_planner.cpp
  separable.cpp
  planner.cpp
)
target_include_directories(grasp_plan PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grasp_plan PUBLIC grasp::motion grasp::sweep grasp::blocking gmpxx gmp
                      PRIVATE grasp_warnings nlohmann_json::nlohmann_json)
add_library(grasp::plan ALIAS grasp_plan)
