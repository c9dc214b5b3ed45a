# Local motion (thesis §3.3): twists, freedom cones, USEFUL-DIRECTIONS.
# cddlib's exact (GMP rational) variant does the H→V conversions.
find_path(GRASP_CDD_INCLUDE_DIR cddlib/cdd.h REQUIRED)
find_library(GRASP_CDDGMP_LIBRARY cddgmp REQUIRED)
find_library(GRASP_GMP_LIBRARY gmp REQUIRED)

add_library(grasp_motion
  local_freedom.cpp
  useful_directions.cpp
  exact_cone.cpp
)
add_library(grasp::motion ALIAS grasp_motion)
target_include_directories(grasp_motion PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(grasp_motion SYSTEM PRIVATE ${GRASP_CDD_INCLUDE_DIR})
target_link_libraries(grasp_motion PUBLIC grasp::contact
                      PRIVATE grasp_warnings ${GRASP_CDDGMP_LIBRARY} ${GRASP_GMP_LIBRARY})
