grasp_test(grasp_plan_tests
  and_or_graph_test.cpp
  sequence_choice_test.cpp
  partitionings_test.cpp
  decomposer_test.cpp
  expand_test.cpp
  path_planner_test.cpp
  geometric_plan_test.cpp
  soundness_test.cpp
  products_test.cpp
  fixtures_test.cpp
  clearance_plan_test.cpp
  interference_plan_test.cpp
  bearing_test.cpp
  cosmetic_thread_test.cpp
  tolerances_test.cpp
)
target_link_libraries(grasp_plan_tests PRIVATE grasp::plan)
