# Every examples/*.cpp is a program in bin/ run by ctest (label 'example') with no arguments: examples
# carry or generate their own data. examples/sim/*.cpp use the simulator (emonav::sim).
function(emonav_add_example source link_target)
  get_filename_component(_name ${source} NAME_WE)
  add_executable(example_${_name} ${source})
  target_link_libraries(example_${_name} PRIVATE ${link_target})
  # Where the examples find their data (maps, scenarios) when $EMONAV_SOURCE_DIR is not set.
  target_compile_definitions(example_${_name} PRIVATE EMONAV_EXAMPLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  emonav_set_target_options(example_${_name})
  if(EMONAV_BUILD_TESTS)
    add_test(NAME example_${_name} COMMAND example_${_name}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(example_${_name} PROPERTIES LABELS "example" TIMEOUT 300
                         ENVIRONMENT "EMONAV_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endif()
endfunction()

file(GLOB _examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_source ${_examples})
  emonav_add_example(${_source} emonav)
endforeach()
if(EMONAV_WITH_SIM)
  file(GLOB _sim_examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
  foreach(_source ${_sim_examples})
    emonav_add_example(${_source} emonav_sim)
  endforeach()
endif()
