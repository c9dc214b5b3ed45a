grasp_test(grasp_motion_tests
  exact_cone_test.cpp
  translation_cone_test.cpp
  twist_cone_test.cpp
  useful_directions_test.cpp
)
target_link_libraries(grasp_motion_tests PRIVATE grasp::motion)
