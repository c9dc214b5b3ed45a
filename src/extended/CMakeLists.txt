# The extended NDBG (thesis ch. 5): single translations to infinity, exactly. One heavy
# translation unit instantiates CGAL's spherical arrangement with the exact kernel
# (sphere_arrangement.cpp, behind detail/sphere_arrangement.h); keep CGAL out of the others.
find_library(GRASP_MPFR_LIBRARY mpfr REQUIRED)

add_library(grasp_extended
  extended_ndbg.cpp
  assembly_pieces.cpp
  sphere_arrangement.cpp
)
add_library(grasp::extended ALIAS grasp_extended)
target_include_directories(grasp_extended PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grasp_extended PUBLIC grasp::blocking grasp::contact
                      PRIVATE grasp_warnings ${GRASP_MPFR_LIBRARY} ${GRASP_GMP_LIBRARY})
# CGAL's arrangement iterators downcast its DCEL records to the arrangement's own classes, which
# UBSan's vptr check reports inside CGAL: off for this one file (every other check stays).
if(GRASP_SANITIZE)
  set_source_files_properties(sphere_arrangement.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
