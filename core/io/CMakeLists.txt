# Scan, sequence and trajectory files. Internal helpers live in detail/; the public API is the three headers here.
target_sources(canyon_core PRIVATE
  file_bytes.cpp
  number_text.cpp
  text_lines.cpp
  scalar_field.cpp
  field_roles.cpp
  point_times.cpp
  cloud_assembly.cpp
  ascii_records.cpp
  output_fields.cpp
  pcd_header.cpp
  pcd_reader.cpp
  pcd_writer.cpp
  ply_header.cpp
  ply_reader.cpp
  ply_writer.cpp
  kitti_bin.cpp
  scratch.cpp
  scan_io.cpp
  trajectory_io.cpp
  sequence.cpp
  topic_choice.cpp
  recording.cpp
  pointcloud2.cpp
  recordings/ros1_bag_library.cpp
  recordings/ros1_bag_records.cpp
  recordings/ros1_bag.cpp
  recordings/velodyne_models.cpp
  recordings/velodyne_packets.cpp
  recordings/velodyne_pcap.cpp
  recordings/cdr_pointcloud2.cpp
  recordings/ros2_bag.cpp
  recordings/mcap_records.cpp
  recordings/mcap_index.cpp
  recordings/mcap_file.cpp
  recordings/rosbag2_sqlite.cpp
)
# The recording readers' libraries stay private: canyon's headers never include theirs.
target_link_libraries(canyon_core PRIVATE canyon::rosbag canyon::pcap canyon::zstd canyon::lz4 BZip2::BZip2 ZLIB::ZLIB
                      SQLite::SQLite3 yaml-cpp)
