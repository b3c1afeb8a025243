# Finds what reading ROS 1 bags needs (Debian: librosbag-dev) without ROS's own CMake configs, which run
# catkin/ament Python at configure time: the headers and the libraries that reading and writing a bag link.
# Defines RosbagReader_FOUND and the imported target Rosbag::reader.
find_path(RosbagReader_INCLUDE_DIR rosbag/bag.h)
# rosbag/bag.h includes the headers of pluginlib and of what pluginlib uses, which Debian puts one folder
# deeper (/usr/include/<name>/<name>/...).
set(_rosbag_header_dirs "")
foreach(_dep pluginlib/class_loader.hpp class_loader/class_loader.hpp rcpputils/shared_library.hpp
             rcutils/shared_library.h ament_index_cpp/get_package_prefix.hpp)
  string(REGEX REPLACE "/.*" "" _name ${_dep})
  find_path(RosbagReader_${_name}_INCLUDE_DIR ${_dep} PATH_SUFFIXES ${_name})
  list(APPEND _rosbag_header_dirs RosbagReader_${_name}_INCLUDE_DIR)
endforeach()
set(_rosbag_libs rosbag rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
set(_rosbag_paths "")
foreach(_lib ${_rosbag_libs})
  find_library(RosbagReader_${_lib}_LIBRARY ${_lib})
  list(APPEND _rosbag_paths RosbagReader_${_lib}_LIBRARY)
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(RosbagReader REQUIRED_VARS RosbagReader_INCLUDE_DIR ${_rosbag_header_dirs} ${_rosbag_paths})
if(RosbagReader_FOUND AND NOT TARGET Rosbag::reader)
  add_library(Rosbag::reader INTERFACE IMPORTED)
  set(_dirs ${RosbagReader_INCLUDE_DIR})
  foreach(_var ${_rosbag_header_dirs})
    list(APPEND _dirs ${${_var}})
  endforeach()
  list(REMOVE_DUPLICATES _dirs)
  set_target_properties(Rosbag::reader PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_dirs}")
  foreach(_lib ${_rosbag_libs})
    set_property(TARGET Rosbag::reader APPEND PROPERTY INTERFACE_LINK_LIBRARIES "${RosbagReader_${_lib}_LIBRARY}")
  endforeach()
endif()
