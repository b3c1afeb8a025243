# libFuzzer targets for emonav's loaders and scan processing. A separate project so that the regular
# (GCC) builds are unaffected; it builds the library itself from ../ with the fuzzing instrumentation.
#
#   CC=clang CXX=clang++ cmake -S fuzz -B build-fuzz -DEMONAV_BUILD_FUZZERS=ON
#   cmake --build build-fuzz -j2
#   ./scripts/fuzz 60          # builds, seeds the corpora and runs every target for 60 s
#
# Each target is bin/fuzz_<name>; fuzz/README.md explains the input layouts.
cmake_minimum_required(VERSION 3.22)
project(emonav_fuzz LANGUAGES CXX)

option(EMONAV_BUILD_FUZZERS "Build the libFuzzer targets (needs clang with compiler-rt)" ON)
if(NOT EMONAV_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "The fuzz targets need clang (libFuzzer): configure with CXX=clang++")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Everything (the library included) is instrumented for coverage, ASan and UBSan; only the fuzz
# executables link libFuzzer's main.
set(_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                -fno-omit-frame-pointer)
add_compile_options(${_fuzz_flags})
add_link_options(-fsanitize=address,undefined)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

set(EMONAV_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(EMONAV_BUILD_EXAMPLES OFF CACHE BOOL "" FORCE)
set(EMONAV_BUILD_CLI OFF CACHE BOOL "" FORCE)
set(EMONAV_BUILD_BENCHMARKS OFF CACHE BOOL "" FORCE)
# The simulator library is not built here: the scenario target compiles the scenario loader alone.
set(EMONAV_WITH_SIM OFF CACHE BOOL "" FORCE)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. emonav EXCLUDE_FROM_ALL)

function(emonav_add_fuzzer name)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_options(fuzz_${name} PRIVATE -Wall -Wextra)
endfunction()

emonav_add_fuzzer(map_loader emonav::emonav)
find_package(yaml-cpp REQUIRED)
emonav_add_fuzzer(scenario emonav::emonav yaml-cpp)
target_sources(fuzz_scenario PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src/sim/scenario.cpp
                                     ${CMAKE_CURRENT_SOURCE_DIR}/../src/sim/yaml_reader.cpp
                                     ${CMAKE_CURRENT_SOURCE_DIR}/../src/sim/initial_overlap.cpp)
emonav_add_fuzzer(forest emonav::emonav)
emonav_add_fuzzer(trajectory_csv emonav::emonav)
emonav_add_fuzzer(scan emonav::emonav)
