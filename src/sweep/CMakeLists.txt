add_library(grasp_sweep
  valid_motion.cpp
  translation_sweep.cpp
  twist_sweep.cpp
)
add_library(grasp::sweep ALIAS grasp_sweep)
target_link_libraries(grasp_sweep PUBLIC grasp::model PRIVATE grasp_warnings)
target_include_directories(grasp_sweep PRIVATE ${PROJECT_SOURCE_DIR}/src)
