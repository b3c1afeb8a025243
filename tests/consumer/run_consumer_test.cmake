# Stages an install of the emonav build, then configures, builds and runs tests/consumer against it.
# Called by ctest (test consumer_find_package) with EMONAV_BINARY_DIR, EMONAV_CONSUMER_SOURCE,
# EMONAV_WORK_DIR, EMONAV_EIGEN_INCLUDE_DIRS, CMAKE_BUILD_TYPE and CMAKE_CXX_COMPILER.
set(prefix "${EMONAV_WORK_DIR}/prefix")
set(build "${EMONAV_WORK_DIR}/build")
file(REMOVE_RECURSE "${EMONAV_WORK_DIR}")

function(run_step)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer test step failed (${rc}): ${ARGV}")
  endif()
endfunction()

run_step(${CMAKE_COMMAND} --install "${EMONAV_BINARY_DIR}" --prefix "${prefix}")
# The installed headers are exactly the source tree's include/ (the simulator's only with the simulator):
# the CLI's harness (src/harness/) is never installed.
get_filename_component(source_include "${EMONAV_CONSUMER_SOURCE}/../../include" ABSOLUTE)
file(GLOB_RECURSE public_headers RELATIVE "${source_include}" "${source_include}/*")
if(NOT EXISTS "${prefix}/lib/pkgconfig/emonav-sim.pc")
  list(FILTER public_headers EXCLUDE REGEX "^emonav/sim(/|\\.hpp$)")
endif()
file(GLOB_RECURSE installed_headers RELATIVE "${prefix}/include" "${prefix}/include/*")
list(SORT public_headers)
list(SORT installed_headers)
if(NOT public_headers STREQUAL installed_headers)
  message(FATAL_ERROR "the installed headers differ from the public ones:\n  installed: ${installed_headers}\n"
                      "  public: ${public_headers}")
endif()
run_step(${CMAKE_COMMAND} -S "${EMONAV_CONSUMER_SOURCE}" -B "${build}"
         -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
         -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
run_step(${CMAKE_COMMAND} --build "${build}" -j 2)
run_step("${build}/consumer")
run_step("${build}/consumer_core")
# The header-only core with nothing but include folders: the installed headers and Eigen's, no library.
set(eigen_flags "")
foreach(dir ${EMONAV_EIGEN_INCLUDE_DIRS})
  list(APPEND eigen_flags "-I${dir}")
endforeach()
run_step(${CMAKE_CXX_COMPILER} -std=c++17 "${EMONAV_CONSUMER_SOURCE}/core_main.cpp" -o "${build}/consumer_core_bare"
         "-I${prefix}/include" ${eigen_flags})
run_step("${build}/consumer_core_bare")
# The whole navigator is header-only too: the example that runs it without the simulator (a room, an
# angry person, the robot's motion integrated from the commands) builds and reaches its goal the same way.
set(navigator_example "${EMONAV_CONSUMER_SOURCE}/../../examples/social_navigator.cpp")
if(EXISTS "${navigator_example}")
  run_step(${CMAKE_CXX_COMPILER} -std=c++17 -O2 "${navigator_example}" -o "${build}/navigator_bare"
           "-I${prefix}/include" ${eigen_flags})
  run_step("${build}/navigator_bare")
endif()
if(EXISTS "${build}/consumer_sim")
  # The default loop runs the leg detector on the shipped model: take the staged install's copy.
  set(model "${prefix}/share/emonav/models/legs_default.forest")
  if(NOT EXISTS "${model}")
    message(FATAL_ERROR "the install did not stage the leg model: ${model}")
  endif()
  run_step(${CMAKE_COMMAND} -E env "EMONAV_LEG_MODEL=${model}" "${build}/consumer_sim")
endif()
# The installed CLI finds the model installed beside it (no environment variable, relocated prefix).
set(cli "${prefix}/bin/emonav")
if(EXISTS "${cli}" AND EXISTS "${EMONAV_CONSUMER_SOURCE}/../../examples/scenarios/paper/neutral.yaml")
  run_step(${CMAKE_COMMAND} -E env --unset=EMONAV_LEG_MODEL "${cli}" sim
           "${EMONAV_CONSUMER_SOURCE}/../../examples/scenarios/paper/neutral.yaml" --out "${EMONAV_WORK_DIR}/sim_out")
  file(READ "${EMONAV_WORK_DIR}/sim_out/summary.md" summary)
  string(FIND "${summary}" "leg model: ${prefix}/share/emonav/models/legs_default.forest" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the installed emonav did not use its own model:\n${summary}")
  endif()
endif()
# The pkg-config files beside the CMake package: compile and link the same programs with them alone, with
# a plain `pkg-config --cflags --libs` (no --static): the default static archives must link that way.
find_program(PKG_CONFIG_EXECUTABLE pkg-config)
if(PKG_CONFIG_EXECUTABLE)
  set(ENV{PKG_CONFIG_PATH} "${prefix}/lib/pkgconfig")
  function(pc_flags_of package out)
    execute_process(COMMAND ${PKG_CONFIG_EXECUTABLE} --cflags --libs ${package}
                    OUTPUT_VARIABLE flags OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "pkg-config --cflags --libs ${package} failed (${rc})")
    endif()
    separate_arguments(flags UNIX_COMMAND "${flags}")
    set(${out} ${flags} PARENT_SCOPE)
  endfunction()
  execute_process(COMMAND ${PKG_CONFIG_EXECUTABLE} --libs emonav-core OUTPUT_VARIABLE core_libs
                  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR core_libs MATCHES "-l")
    message(FATAL_ERROR "emonav-core.pc should link nothing (${rc}): ${core_libs}")
  endif()
  pc_flags_of(emonav-core pc_core_flags)
  run_step(${CMAKE_CXX_COMPILER} -std=c++17 "${EMONAV_CONSUMER_SOURCE}/core_main.cpp" -o "${build}/consumer_core_pc"
           ${pc_core_flags})
  run_step("${build}/consumer_core_pc")
  pc_flags_of(emonav pc_flags)
  run_step(${CMAKE_CXX_COMPILER} -std=c++17 "${EMONAV_CONSUMER_SOURCE}/main.cpp" -o "${build}/consumer_pc" ${pc_flags})
  run_step("${build}/consumer_pc")
  if(EXISTS "${prefix}/lib/pkgconfig/emonav-sim.pc")
    pc_flags_of(emonav-sim pc_sim_flags)
    run_step(${CMAKE_CXX_COMPILER} -std=c++17 "${EMONAV_CONSUMER_SOURCE}/sim_main.cpp" -o "${build}/consumer_sim_pc"
             ${pc_sim_flags})
    run_step(${CMAKE_COMMAND} -E env "EMONAV_LEG_MODEL=${prefix}/share/emonav/models/legs_default.forest"
             "${build}/consumer_sim_pc")
  endif()
endif()
message(STATUS "consumer project built and ran against the installed emonav package")
