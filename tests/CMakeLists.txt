# Unit tests: one Catch2 executable per module folder tests/unit/<module>/ (test_<module>), each file a
# set of TEST_CASEs. Tests that need the simulator live in tests/unit/sim/ and link emonav::sim and the
# harness (emonav_harness: studies, soak, outputs, the expect: checker).
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(emonav_catch_main OBJECT catch_main.cpp)
target_link_libraries(emonav_catch_main PUBLIC Catch2::Catch2)

# Tests find optional data (the shared real scans) through this directory; they skip when it is absent.
get_filename_component(EMONAV_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
set(EMONAV_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

file(GLOB _module_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(_dir ${_module_dirs})
  if(NOT IS_DIRECTORY ${_dir})
    continue()
  endif()
  get_filename_component(_module ${_dir} NAME)
  if(_module STREQUAL "sim" AND NOT EMONAV_WITH_SIM)
    continue()
  endif()
  if(_module STREQUAL "cli" AND NOT (EMONAV_BUILD_CLI AND EMONAV_WITH_SIM))
    continue()  # the CLI's tests run the built program, its simulator commands among them
  endif()
  if(_module STREQUAL "bag" AND NOT EMONAV_WITH_ROSBAG)
    continue()  # ROS bags as input need librosbag (Debian: librosbag-dev)
  endif()
  file(GLOB _sources CONFIGURE_DEPENDS ${_dir}/*.cpp)
  if(NOT _sources)
    continue()
  endif()
  add_executable(test_${_module} ${_sources} $<TARGET_OBJECTS:emonav_catch_main>)
  target_link_libraries(test_${_module} PRIVATE emonav Catch2::Catch2 nlohmann_json::nlohmann_json)
  if(_module STREQUAL "sim")
    target_link_libraries(test_${_module} PRIVATE emonav_harness)  # skipped above without the simulator
  elseif(_module STREQUAL "cli")
    target_link_libraries(test_${_module} PRIVATE emonav_sim)  # skipped above without it
  endif()
  if(_module STREQUAL "bag")
    target_link_libraries(test_${_module} PRIVATE emonav_bag)
  endif()
  target_include_directories(test_${_module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  if(_module STREQUAL "cli")
    # The CLI's own helpers (progress lines) are tested directly; the commands through the built program.
    target_sources(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/src/cli/progress.cpp)
    target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
  endif()
  target_compile_definitions(test_${_module} PRIVATE
    EMONAV_SHARED_DIR="${EMONAV_SHARED_DIR}"
    EMONAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    EMONAV_BINARY_DIR="${PROJECT_BINARY_DIR}")
  emonav_set_target_options(test_${_module})
  catch_discover_tests(test_${_module} TEST_PREFIX "${_module}: " PROPERTIES LABELS "unit;${_module}")
endforeach()

# Downstream use: configure and build tests/consumer against a staged install of this build, then run it.
if(NOT EMONAV_SANITIZE)
  get_target_property(_eigen_include_dirs Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  add_test(NAME consumer_find_package
           COMMAND ${CMAKE_COMMAND}
             -DEMONAV_BINARY_DIR=${PROJECT_BINARY_DIR}
             -DEMONAV_CONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
             -DEMONAV_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
             "-DEMONAV_EIGEN_INCLUDE_DIRS=${_eigen_include_dirs}"
             -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
             -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
             -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
  set_tests_properties(consumer_find_package PROPERTIES LABELS "consumer" TIMEOUT 600)
endif()

# A real single-node Slurm cluster (munged, slurmctld, slurmd on 127.0.0.1, in a temporary folder) runs
# scripts/study-slurm: a 2-shard job array and the dependent merge must equal a single `emonav study` run.
# Skipped (exit 77) without root or without slurm-wlm and munge, unless EMONAV_REQUIRE_SLURM=1.
if(EMONAV_BUILD_CLI AND EMONAV_WITH_SIM AND NOT EMONAV_SANITIZE)
  add_test(NAME slurm_study_shards
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/study_slurm_test.sh $<TARGET_FILE:emonav_cli>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_study_shards PROPERTIES LABELS "slurm" TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()

# A small soak (10 random scenarios through the whole loop: leg detector, tracker, DWA); under the
# sanitizer build this is the ASan/UBSan soak of CI. `emonav soak --scenarios 200` is the full run.
if(EMONAV_BUILD_CLI AND EMONAV_WITH_SIM)
  add_test(NAME soak_small
           COMMAND emonav_cli soak --scenarios 10 --seed 1 --duration 30
                   --leg-model ${PROJECT_SOURCE_DIR}/models/legs_default.forest)
  set_tests_properties(soak_small PROPERTIES LABELS "soak" TIMEOUT 900
                       FAIL_REGULAR_EXPRESSION "ERROR: AddressSanitizer|runtime error|LeakSanitizer")
endif()

# The replay page in a real browser: headless Chromium with the network off opens the page `emonav sim`
# writes for tests/data/replay_scene.yaml, and one with every optional part filled (replay_fixture), and
# checks them from the page's own state (tests/browser/replay_browser_test.py). Skips (77) without
# Chromium unless EMONAV_REQUIRE_BROWSER=1, which ./scripts/test sets after installing it.
find_package(Python3 COMPONENTS Interpreter)
if("$ENV{EMONAV_REQUIRE_BROWSER}" STREQUAL "1" AND NOT Python3_Interpreter_FOUND)
  message(FATAL_ERROR "EMONAV_REQUIRE_BROWSER=1 but no Python 3 interpreter was found for the browser test")
endif()
if(EMONAV_BUILD_CLI AND EMONAV_WITH_SIM AND Python3_Interpreter_FOUND AND NOT EMONAV_SANITIZE)
  add_executable(replay_fixture browser/replay_fixture.cpp)
  target_link_libraries(replay_fixture PRIVATE emonav_sim)
  emonav_set_target_options(replay_fixture)
  add_test(NAME browser_replay
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/browser/replay_browser_test.py
                   --emonav $<TARGET_FILE:emonav_cli> --fixture $<TARGET_FILE:replay_fixture>
                   --scenario ${CMAKE_CURRENT_SOURCE_DIR}/data/replay_scene.yaml
                   --work ${CMAKE_CURRENT_BINARY_DIR}/browser_replay
                   --screenshot ${CMAKE_CURRENT_BINARY_DIR}/browser_replay/replay.png --timeout 150)
  set_tests_properties(browser_replay PROPERTIES LABELS "browser" TIMEOUT 180 SKIP_RETURN_CODE 77)
endif()

# Docs that cannot go stale: the hello-world code block of docs/index.md is extracted at configure time,
# compiled and run as a test (re-extracted whenever docs/index.md changes).
set(_docs_index ${PROJECT_SOURCE_DIR}/docs/index.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_docs_index})
file(READ ${_docs_index} _docs_text)
string(FIND "${_docs_text}" "## Hello world" _docs_hello_at)
set(_docs_hello_end -1)
if(_docs_hello_at GREATER -1)
  string(SUBSTRING "${_docs_text}" ${_docs_hello_at} -1 _docs_text)
  string(FIND "${_docs_text}" "```cpp\n" _docs_code_at)
  if(_docs_code_at GREATER -1)
    math(EXPR _docs_code_at "${_docs_code_at} + 7")
    string(SUBSTRING "${_docs_text}" ${_docs_code_at} -1 _docs_text)
    string(FIND "${_docs_text}" "```" _docs_hello_end)
  endif()
endif()
if(_docs_hello_end GREATER 0)
  string(SUBSTRING "${_docs_text}" 0 ${_docs_hello_end} _docs_hello_code)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/docs_hello_world.cpp "${_docs_hello_code}")
  add_executable(docs_hello_world ${CMAKE_CURRENT_BINARY_DIR}/docs_hello_world.cpp)
  target_link_libraries(docs_hello_world PRIVATE emonav)
  emonav_set_target_options(docs_hello_world)
  add_test(NAME docs_hello_world COMMAND docs_hello_world)
  set_tests_properties(docs_hello_world PROPERTIES LABELS "unit;docs")
else()
  message(FATAL_ERROR "docs/index.md has no '## Hello world' section with a ```cpp block")
endif()

# Every public header compiles on its own with -std=c++17 (one generated translation unit per header): on
# with EMONAV_CHECK_HEADERS, which ./scripts/test sets; a developer's build skips these TUs. They compile
# header-only, as a user of emonav::core does (the simulator's with emonav::sim), so the inline definitions
# in <module>/impl/ are checked through the public header that includes them (the only way they are ever
# included; each includes that header too, so a TU of its own would compile the same code). The compiled
# mode (EMONAV_COMPILED) is what the rest of the build uses.
if(EMONAV_CHECK_HEADERS AND NOT EMONAV_SANITIZE)
  file(GLOB_RECURSE _public_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
       ${PROJECT_SOURCE_DIR}/include/emonav/*.hpp)
  list(FILTER _public_headers EXCLUDE REGEX "/impl/")
  set(_header_tus "")
  set(_sim_header_tus "")
  foreach(_header ${_public_headers})
    string(MAKE_C_IDENTIFIER ${_header} _id)
    set(_tu ${CMAKE_CURRENT_BINARY_DIR}/header_check/${_id}.cpp)
    if(NOT EXISTS ${_tu})
      file(WRITE ${_tu} "#include <${_header}>\n#include <${_header}>  // include guard check\n")
    endif()
    if(_header MATCHES "^emonav/sim")
      list(APPEND _sim_header_tus ${_tu})
    else()
      list(APPEND _header_tus ${_tu})
    endif()
  endforeach()
  add_library(emonav_header_check OBJECT ${_header_tus})
  target_link_libraries(emonav_header_check PRIVATE emonav_core)
  set_target_properties(emonav_header_check PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  emonav_set_target_options(emonav_header_check)
  if(EMONAV_WITH_SIM AND _sim_header_tus)
    add_library(emonav_sim_header_check OBJECT ${_sim_header_tus})
    target_link_libraries(emonav_sim_header_check PRIVATE emonav_sim)
    set_target_properties(emonav_sim_header_check PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
    emonav_set_target_options(emonav_sim_header_check)
  endif()
  # The harness's headers (not installed) compile on their own too.
  if(TARGET emonav_harness)
    file(GLOB _harness_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/src/harness/include
         ${PROJECT_SOURCE_DIR}/src/harness/include/emonav_harness/*.hpp)
    set(_harness_header_tus "")
    foreach(_header ${_harness_headers})
      string(MAKE_C_IDENTIFIER ${_header} _id)
      set(_tu ${CMAKE_CURRENT_BINARY_DIR}/header_check/${_id}.cpp)
      if(NOT EXISTS ${_tu})
        file(WRITE ${_tu} "#include <${_header}>\n#include <${_header}>  // include guard check\n")
      endif()
      list(APPEND _harness_header_tus ${_tu})
    endforeach()
    add_library(emonav_harness_header_check OBJECT ${_harness_header_tus})
    target_link_libraries(emonav_harness_header_check PRIVATE emonav_harness)
    set_target_properties(emonav_harness_header_check PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
    emonav_set_target_options(emonav_harness_header_check)
  endif()
endif()

# The layering of docs/index.md (Architecture) is the include graph: scripts/check_layers fails on an
# include its table does not allow, on a module folder that is not in the table, on an edge no file uses
# and on docs that disagree; its self-test proves on made-up trees (in a temporary folder) that it does.
if(Python3_Interpreter_FOUND)
  add_test(NAME check_layers
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_layers ${PROJECT_SOURCE_DIR})
  add_test(NAME check_layers_self_test
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_layers --self-test)
  set_tests_properties(check_layers check_layers_self_test PROPERTIES LABELS "lint" TIMEOUT 60)
else()
  message(WARNING "no Python 3 interpreter: the layering tests check_layers and check_layers_self_test "
                  "are not added")
endif()

# Every C++ file is laid out as .clang-format says (scripts/check_format, pinned to clang-format 14; skips
# with 77 without it unless EMONAV_REQUIRE_CLANG_FORMAT=1, which ./scripts/test sets after installing it); its
# self-test proves on a made-up file that the check fails and that --fix repairs.
add_test(NAME check_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format ${PROJECT_SOURCE_DIR})
add_test(NAME check_format_self_test COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format --self-test)
set_tests_properties(check_format check_format_self_test PROPERTIES LABELS "lint" TIMEOUT 120 SKIP_RETURN_CODE 77)
