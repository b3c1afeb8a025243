# Benchmarks: every bench/*.cpp becomes bench_<name> (bench/sim_*.cpp link the simulator, sim_study also
# the harness). Each is
# registered twice: a full run (label 'bench', excluded from scripts/test) and a short smoke pass
# (label 'smoke', run by scripts/test). Each prints lines
#   BENCH name=<id> median_ns=<n> [peer=<id> ratio=<r>]
# Peers are optional and bench-only: OpenCV (EMONAV_HAVE_OPENCV), Boost.Graph (EMONAV_HAVE_BOOST_GRAPH).
# scripts/test switches them off on purpose (CMAKE_DISABLE_FIND_PACKAGE_OpenCV / _Boost), so that CI compiles
# what a fresh machine compiles; scripts/bench sets EMONAV_REQUIRE_BENCH_PEERS so a missing peer stops it.
option(EMONAV_REQUIRE_BENCH_PEERS "Fail the configuration when a benchmark peer (OpenCV, Boost.Graph) is missing" OFF)
find_package(OpenCV QUIET COMPONENTS core imgproc ml)
find_package(Boost QUIET)
set(_emonav_have_boost_graph OFF)
if(Boost_FOUND AND EXISTS "${Boost_INCLUDE_DIRS}/boost/graph/dijkstra_shortest_paths.hpp")
  set(_emonav_have_boost_graph ON)
endif()
if(OpenCV_FOUND)
  set(_emonav_have_opencv ON)
else()
  set(_emonav_have_opencv OFF)
endif()
message(STATUS "emonav benchmark peers: OpenCV ${_emonav_have_opencv}, Boost.Graph ${_emonav_have_boost_graph}")
if(EMONAV_REQUIRE_BENCH_PEERS AND NOT (_emonav_have_opencv AND _emonav_have_boost_graph))
  message(FATAL_ERROR "EMONAV_REQUIRE_BENCH_PEERS: OpenCV (libopencv-dev) and Boost.Graph (libboost-graph-dev) "
                      "are both needed; found OpenCV ${_emonav_have_opencv}, Boost.Graph ${_emonav_have_boost_graph}")
endif()
get_filename_component(EMONAV_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_source ${_benches})
  get_filename_component(_name ${_source} NAME_WE)
  if(_name MATCHES "^sim_" AND NOT EMONAV_WITH_SIM)
    continue()
  endif()
  add_executable(bench_${_name} ${_source})
  target_include_directories(bench_${_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(bench_${_name} PRIVATE emonav)
  target_compile_definitions(bench_${_name} PRIVATE EMONAV_SHARED_DIR="${EMONAV_SHARED_DIR}"
                             EMONAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(_name MATCHES "^sim_")
    target_link_libraries(bench_${_name} PRIVATE emonav_sim)
  endif()
  if(_name STREQUAL "sim_study")
    target_link_libraries(bench_${_name} PRIVATE emonav_harness)  # the study runner (the CLI's harness)
  endif()
  if(_name STREQUAL "global_planner" AND TARGET emonav_cli)
    # The cold plan is measured through the command line tool itself (`emonav plan`, one plan per process).
    target_compile_definitions(bench_${_name} PRIVATE EMONAV_CLI_PATH="$<TARGET_FILE:emonav_cli>")
    add_dependencies(bench_${_name} emonav_cli)
  endif()
  if(_emonav_have_opencv)
    target_link_libraries(bench_${_name} PRIVATE ${OpenCV_LIBS})
    target_include_directories(bench_${_name} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
    target_compile_definitions(bench_${_name} PRIVATE EMONAV_HAVE_OPENCV=1)
  endif()
  if(_emonav_have_boost_graph)
    target_include_directories(bench_${_name} SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
    target_compile_definitions(bench_${_name} PRIVATE EMONAV_HAVE_BOOST_GRAPH=1)
  endif()
  emonav_set_target_options(bench_${_name})
  add_test(NAME bench_${_name} COMMAND bench_${_name})
  set_tests_properties(bench_${_name} PROPERTIES LABELS "bench" TIMEOUT 1800 RUN_SERIAL TRUE)
  add_test(NAME smoke_bench_${_name} COMMAND bench_${_name} --smoke)
  set_tests_properties(smoke_bench_${_name} PROPERTIES LABELS "smoke" TIMEOUT 300)
endforeach()
