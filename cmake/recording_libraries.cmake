# The libraries behind the recording readers (core/io/recordings), all from Debian 12, as imported targets:
#   canyon::rosbag  ROS 1 bags (librosbag-storage-dev: rosbag_storage, roscpp_serialization, roslz4, ...)
#   canyon::pcap    Velodyne packet captures (libpcap-dev)
#   canyon::zstd, canyon::lz4, BZip2::BZip2, ZLIB::ZLIB, SQLite::SQLite3, yaml-cpp: MCAP chunks, rosbag2 bags
find_package(PkgConfig REQUIRED)
find_package(BZip2 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(yaml-cpp REQUIRED)
pkg_check_modules(CANYON_ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(CANYON_LZ4 REQUIRED IMPORTED_TARGET liblz4)
pkg_check_modules(CANYON_PCAP REQUIRED IMPORTED_TARGET libpcap)
add_library(canyon::zstd ALIAS PkgConfig::CANYON_ZSTD)
add_library(canyon::lz4 ALIAS PkgConfig::CANYON_LZ4)
add_library(canyon::pcap ALIAS PkgConfig::CANYON_PCAP)

# rosbag_storage ships a catkin-style package file that expects a catkin workspace, so it is found by hand:
# its headers include pluginlib's and class_loader's, which Debian installs one level down.
find_path(CANYON_ROSBAG_INCLUDE rosbag/bag.h REQUIRED)
find_path(CANYON_PLUGINLIB_INCLUDE pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib REQUIRED)
find_path(CANYON_CLASS_LOADER_INCLUDE class_loader/multi_library_class_loader.hpp PATH_SUFFIXES class_loader REQUIRED)
set(canyon_rosbag_libraries "")
foreach(lib rosbag_storage roscpp_serialization roslz4 rostime cpp_common console_bridge boost_filesystem)
  find_library(CANYON_LIB_${lib} ${lib} REQUIRED)
  list(APPEND canyon_rosbag_libraries ${CANYON_LIB_${lib}})
endforeach()
add_library(canyon_rosbag INTERFACE IMPORTED)
target_include_directories(canyon_rosbag SYSTEM INTERFACE ${CANYON_ROSBAG_INCLUDE} ${CANYON_PLUGINLIB_INCLUDE}
                           ${CANYON_CLASS_LOADER_INCLUDE})
target_link_libraries(canyon_rosbag INTERFACE ${canyon_rosbag_libraries})
add_library(canyon::rosbag ALIAS canyon_rosbag)
