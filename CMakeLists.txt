cmake_minimum_required(VERSION 3.22)
project(grasp VERSION 0.1.0 LANGUAGES CXX)

# GRASP: geometric assembly sequence planning (R. H. Wilson, Stanford 1992).
# The design as built is docs/design.md; docs/ holds the conventions chosen here.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRASP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GRASP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(GRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRASP_WERROR "Treat warnings as errors (the project's own CI)" OFF)
option(GRASP_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (Clang; scripts/fuzz)" OFF)

find_program(GRASP_CCACHE ccache)
if(GRASP_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${GRASP_CCACHE})
endif()

# Results must be identical byte for byte on any machine: no fused multiply-add contraction.
add_compile_options(-ffp-contract=off)

add_library(grasp_warnings INTERFACE)
# A local that hides another local: GCC's -Wshadow=local, Clang's nearest (the fuzz build).
target_compile_options(grasp_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<IF:$<CXX_COMPILER_ID:GNU>,-Wshadow=local,-Wshadow-uncaptured-local>
                       -Wno-deprecated-declarations $<$<BOOL:${GRASP_WERROR}>:-Werror>)
# GCC 12 warns falsely about std::string copies at -O3 (GCC bug 105329, -Wrestrict).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(grasp_warnings INTERFACE -Wno-restrict)
endif()

if(GRASP_SANITIZE)
  # GCC's flow analysis sees through the sanitizer instrumentation poorly and reports
  # maybe-uninitialized in the standard library (std::regex, std::function).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(grasp_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GRASP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRASP_BUILD_FUZZERS needs Clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++-14, as scripts/fuzz does")
  endif()
  # Coverage for libFuzzer in every library; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCASCADE REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(web)
add_subdirectory(src)
add_subdirectory(apps/grasp)
add_subdirectory(tools)

if(GRASP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(GRASP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(GRASP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
