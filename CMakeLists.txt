cmake_minimum_required(VERSION 3.22)
project(emonav VERSION 0.1.0
        DESCRIPTION "Social robot navigation with emotion-adaptive proxemics"
        LANGUAGES CXX)

# Options are prefixed and default ON only when emonav is the top-level project, so that a parent project
# pulling emonav in with add_subdirectory/FetchContent gets the library alone.
set(_emonav_top OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_emonav_top ON)
endif()
option(EMONAV_BUILD_TESTS "Build the unit tests (Catch2) and register them with ctest" ${_emonav_top})
option(EMONAV_BUILD_EXAMPLES "Build the example programs in examples/" ${_emonav_top})
option(EMONAV_BUILD_BENCHMARKS "Build the benchmarks in bench/ (ctest label 'bench')" OFF)
option(EMONAV_BUILD_CLI "Build the emonav command-line tool" ${_emonav_top})
option(EMONAV_WITH_SIM "Build emonav::sim, the Box2D world" ON)
option(EMONAV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(EMONAV_WERROR "Treat compiler warnings as errors" OFF)
option(EMONAV_CHECK_HEADERS "Compile every public header on its own (with the tests)" OFF)

if(_emonav_top AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)  # never override a parent project
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(_emonav_top)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(EmonavCompilerOptions)
include(GNUInstallDirs)

# The shared libraries' ABI version: before 1.0 every minor release may break it (0.1, 0.2, ...), after
# it only a major one.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(EMONAV_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(EMONAV_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.6 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # header-only; used privately (JSON output), never in public headers

# ---------------------------------------------------------------------------------------------- library
# Split by dependency. emonav::core is header-only (Eigen alone): core, proxemics, the costmap grid with its
# layers and inflation, planning, perception inference (segmentation, features, forest evaluation, the
# detector, the tracker), the metric maths and the navigator; a public header carries its inline
# definitions in <module>/impl/ (emonav::core_compiled below is the same, compiled once). What pulls a
# third-party library or does file I/O is compiled:
# emonav::io (map_server maps, YAML configs, model files, scan/track/trajectory CSV, metrics JSON;
# yaml-cpp), emonav::safety (the FCL distance checks). emonav::emonav is the umbrella: it links all of
# them and holds, compiled, forest training, the leg-detector evaluation tools, the episode recorder and
# the report writers.
add_library(emonav_core INTERFACE)
add_library(emonav::core ALIAS emonav_core)
target_compile_features(emonav_core INTERFACE cxx_std_17)
target_include_directories(emonav_core INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(emonav_core INTERFACE Eigen3::Eigen)
set_target_properties(emonav_core PROPERTIES EXPORT_NAME core)

# emonav_compiled_library(NAME EXPORT_NAME SOURCES...): a compiled part with the project's options.
function(emonav_compiled_library name export_name)
  add_library(${name} ${ARGN})
  add_library(emonav::${export_name} ALIAS ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${export_name} POSITION_INDEPENDENT_CODE ON
                        VERSION ${PROJECT_VERSION} SOVERSION ${EMONAV_SOVERSION})
  # Position-independent code lets a shared library's functions be replaced at load time, and GCC then
  # keeps from inlining one into another; emonav promises no such replacement, so its calls inline as in
  # the header-only build (without this the compiled core's leg segmentation ran at half speed).
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${name} PRIVATE -fno-semantic-interposition)
  endif()
  emonav_set_target_options(${name})
endfunction()

# emonav::core_compiled: the same core compiled once, with EMONAV_COMPILED (emonav/core/inline.hpp), so that
# its headers declare and do not define. The compiled parts below link it and pass EMONAV_COMPILED on: they,
# the CLI, the tests and every user of emonav::emonav compile each definition once instead of in every
# translation unit that includes a header (a build in one mode only; emonav::core alone stays header-only).
set(_emonav_core_compiled_sources
    src/costmap/definitions.cpp src/metrics/definitions.cpp src/nav/definitions.cpp
    src/perception/definitions.cpp src/planning/definitions.cpp src/proxemics/definitions.cpp)
emonav_compiled_library(emonav_core_compiled core_compiled ${_emonav_core_compiled_sources})
target_link_libraries(emonav_core_compiled PUBLIC emonav_core)
target_compile_definitions(emonav_core_compiled PUBLIC EMONAV_COMPILED)

set(_emonav_io_sources
    src/costmap/map_io.cpp src/costmap/pgm.cpp src/costmap/static_layer_file.cpp src/costmap/social_layer_yaml.cpp
    src/proxemics/config.cpp
    src/perception/forest_file.cpp src/perception/default_model.cpp src/perception/scan_csv.cpp
    src/perception/tracking_csv.cpp
    src/metrics/trajectory_csv.cpp src/metrics/metrics_json.cpp)
emonav_compiled_library(emonav_io io ${_emonav_io_sources})
target_link_libraries(emonav_io PUBLIC emonav_core_compiled
                      PRIVATE yaml-cpp $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# Where perception::default_leg_model_path() looks for the shipped model (installed copy first).
target_compile_definitions(emonav_io PRIVATE
  EMONAV_MODEL_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/emonav/models"
  EMONAV_MODEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}/models")

emonav_compiled_library(emonav_safety safety src/metrics/physical_safety.cpp)
target_link_libraries(emonav_safety PUBLIC emonav_core_compiled PRIVATE fcl)

file(GLOB _emonav_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/src/perception/*.cpp
     ${PROJECT_SOURCE_DIR}/src/metrics/*.cpp
     ${PROJECT_SOURCE_DIR}/src/report/*.cpp)
list(TRANSFORM _emonav_io_sources PREPEND ${PROJECT_SOURCE_DIR}/)
list(TRANSFORM _emonav_core_compiled_sources PREPEND ${PROJECT_SOURCE_DIR}/)
list(REMOVE_ITEM _emonav_sources ${_emonav_io_sources} ${_emonav_core_compiled_sources}
     ${PROJECT_SOURCE_DIR}/src/metrics/physical_safety.cpp)
# The replay page's skeleton, style and script (src/report/replay/) become string constants of the library.
include(EmonavEmbedAssets)
emonav_embed_assets(OUTPUT ${PROJECT_BINARY_DIR}/generated/replay_assets.cpp NAMESPACE emonav::report::detail
  ASSETS kReplayPage ${PROJECT_SOURCE_DIR}/src/report/replay/page.html
         kReplayStyle ${PROJECT_SOURCE_DIR}/src/report/replay/replay.css
         kReplayScript ${PROJECT_SOURCE_DIR}/src/report/replay/replay.js)
emonav_compiled_library(emonav emonav ${_emonav_sources} ${PROJECT_BINARY_DIR}/generated/replay_assets.cpp)
target_link_libraries(emonav PUBLIC emonav_core_compiled emonav_io emonav_safety
                      PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

file(GLOB _emonav_sim_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/sim/*.cpp)
if(EMONAV_WITH_SIM)
  find_package(box2d 2.4 REQUIRED)
  emonav_compiled_library(emonav_sim sim ${_emonav_sim_sources})
  target_link_libraries(emonav_sim PUBLIC emonav PRIVATE box2d::box2d yaml-cpp)
  target_compile_definitions(emonav_sim PUBLIC EMONAV_WITH_SIM=1)
endif()

# ---------------------------------------------------------------------------------------------- harness
# The experiment harness on top of emonav::sim that the CLI, the tests and the benchmarks share: studies,
# shards, soak, random scenarios, episode output writers, the scenario files' expect: checker and the
# leg-detector recordings. A static library of the build tree only: never installed nor exported. Its
# headers are src/harness/include/emonav_harness/*.hpp (namespace emonav::sim); it also reads YAML with the
# simulator's internal reader (src/sim/yaml_reader.hpp).
if(EMONAV_WITH_SIM AND (EMONAV_BUILD_CLI OR EMONAV_BUILD_TESTS OR EMONAV_BUILD_BENCHMARKS))
  file(GLOB _emonav_harness_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/harness/*.cpp)
  add_library(emonav_harness STATIC ${_emonav_harness_sources})
  target_include_directories(emonav_harness PUBLIC ${PROJECT_SOURCE_DIR}/src/harness/include
                             PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)
  target_link_libraries(emonav_harness PUBLIC emonav_sim PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
  emonav_set_target_options(emonav_harness)
endif()

# ---------------------------------------------------------------------------------------------- bags
# `emonav legs train|eval --bag FILE --topic T` reads ROS 1 bags with librosbag (Debian: librosbag-dev)
# when it is installed: a private library of the CLI, never a dependency of emonav::emonav.
if(EMONAV_BUILD_CLI)
  find_package(RosbagReader QUIET)
  option(EMONAV_WITH_ROSBAG "Read ROS 1 bags in emonav legs (librosbag)" ${RosbagReader_FOUND})
  if(EMONAV_WITH_ROSBAG)
    if(NOT RosbagReader_FOUND)
      message(FATAL_ERROR "EMONAV_WITH_ROSBAG=ON but librosbag was not found (Debian: librosbag-dev)")
    endif()
    add_library(emonav_bag STATIC src/bag/bag_scans.cpp)
    target_include_directories(emonav_bag PUBLIC ${PROJECT_SOURCE_DIR}/src/bag)
    target_link_libraries(emonav_bag PUBLIC emonav Rosbag::reader)
    target_compile_definitions(emonav_bag PUBLIC EMONAV_WITH_ROSBAG=1)
    emonav_set_target_options(emonav_bag)
  endif()
endif()

# ---------------------------------------------------------------------------------------------- CLI
if(EMONAV_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  file(GLOB _emonav_cli_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
  add_executable(emonav_cli ${_emonav_cli_sources})
  target_compile_definitions(emonav_cli PRIVATE EMONAV_VERSION_STRING="${PROJECT_VERSION}")
  set_target_properties(emonav_cli PROPERTIES OUTPUT_NAME emonav)
  target_link_libraries(emonav_cli PRIVATE emonav CLI11::CLI11 yaml-cpp nlohmann_json::nlohmann_json)
  if(EMONAV_WITH_SIM)
    target_link_libraries(emonav_cli PRIVATE emonav_harness)
  endif()
  if(EMONAV_WITH_ROSBAG)
    target_link_libraries(emonav_cli PRIVATE emonav_bag)
  endif()
  emonav_set_target_options(emonav_cli)
endif()

# ---------------------------------------------------------------------------------------------- install
include(CMakePackageConfigHelpers)
set(_emonav_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/emonav)
set(_emonav_targets emonav_core emonav_core_compiled emonav_io emonav_safety emonav)
if(EMONAV_WITH_SIM)
  list(APPEND _emonav_targets emonav_sim)
endif()
install(TARGETS ${_emonav_targets} EXPORT emonavTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(EMONAV_BUILD_CLI)
  install(TARGETS emonav_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# The headers of emonav::emonav; the simulator's (emonav/sim.hpp, emonav/sim/) only with the simulator.
install(DIRECTORY include/emonav DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        PATTERN "sim" EXCLUDE PATTERN "sim.hpp" EXCLUDE)
if(EMONAV_WITH_SIM)
  install(DIRECTORY include/emonav/sim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/emonav)
  install(FILES include/emonav/sim.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/emonav)
endif()
install(EXPORT emonavTargets NAMESPACE emonav:: DESTINATION ${_emonav_cmake_dir})
set(EMONAV_CONFIG_WITH_SIM ${EMONAV_WITH_SIM})
configure_package_config_file(cmake/emonavConfig.cmake.in ${PROJECT_BINARY_DIR}/emonavConfig.cmake
                              INSTALL_DESTINATION ${_emonav_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/emonavConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/emonavConfig.cmake ${PROJECT_BINARY_DIR}/emonavConfigVersion.cmake
        DESTINATION ${_emonav_cmake_dir})
# The .pc files find the prefix relative to their own folder (relocatable, e.g. for staged installs). With
# the default static libraries the private dependencies go where a plain `pkg-config --libs` finds them.
file(RELATIVE_PATH EMONAV_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
get_target_property(_emonav_kind emonav TYPE)
if(_emonav_kind STREQUAL "STATIC_LIBRARY")
  set(EMONAV_PC_LIBRARY_KIND "a static archive")
  set(EMONAV_PC_REQUIRES "yaml-cpp")
  set(EMONAV_PC_REQUIRES_PRIVATE "")
  set(EMONAV_PC_LIBS "-lfcl -lccd")
  set(EMONAV_PC_LIBS_PRIVATE "")
  set(EMONAV_SIM_PC_REQUIRES "box2d yaml-cpp")
  set(EMONAV_SIM_PC_REQUIRES_PRIVATE "")
else()
  set(EMONAV_PC_LIBRARY_KIND "a shared library")
  set(EMONAV_PC_REQUIRES "")
  set(EMONAV_PC_REQUIRES_PRIVATE "yaml-cpp")
  set(EMONAV_PC_LIBS "")
  set(EMONAV_PC_LIBS_PRIVATE "-lfcl -lccd")
  set(EMONAV_SIM_PC_REQUIRES "")
  set(EMONAV_SIM_PC_REQUIRES_PRIVATE "box2d yaml-cpp")
endif()
configure_file(cmake/emonav.pc.in ${PROJECT_BINARY_DIR}/emonav.pc @ONLY)
configure_file(cmake/emonav-core.pc.in ${PROJECT_BINARY_DIR}/emonav-core.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/emonav.pc ${PROJECT_BINARY_DIR}/emonav-core.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(EMONAV_WITH_SIM)
  configure_file(cmake/emonav-sim.pc.in ${PROJECT_BINARY_DIR}/emonav-sim.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/emonav-sim.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/emonav)
install(FILES models/legs_default.forest DESTINATION ${CMAKE_INSTALL_DATADIR}/emonav/models)

# ---------------------------------------------------------------------------------------------- tests etc.
if(EMONAV_BUILD_TESTS OR EMONAV_BUILD_EXAMPLES OR EMONAV_BUILD_BENCHMARKS)
  enable_testing()
endif()
if(EMONAV_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(EMONAV_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(EMONAV_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
