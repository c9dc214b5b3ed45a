grasp_test(grasp_sweep_tests
  translation_test.cpp
  oracle_test.cpp
  twist_test.cpp
  cache_test.cpp
)
target_link_libraries(grasp_sweep_tests PRIVATE grasp::sweep)
