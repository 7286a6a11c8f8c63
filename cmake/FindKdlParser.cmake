# Finds kdl_parser (Debian libkdl-parser-dev: URDF -> KDL tree). Its own CMake
# config is catkin/ament-generated and runs ROS 2's Python tooling at
# configure time, so the header and library are found directly.
# Defines the imported target KdlParser::KdlParser.
find_path(KdlParser_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
find_library(KdlParser_LIBRARY kdl_parser)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(KdlParser REQUIRED_VARS KdlParser_LIBRARY KdlParser_INCLUDE_DIR)
if(KdlParser_FOUND AND NOT TARGET KdlParser::KdlParser)
  add_library(KdlParser::KdlParser UNKNOWN IMPORTED)
  set_target_properties(KdlParser::KdlParser PROPERTIES
    IMPORTED_LOCATION "${KdlParser_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${KdlParser_INCLUDE_DIR}")
endif()
mark_as_advanced(KdlParser_INCLUDE_DIR KdlParser_LIBRARY)
