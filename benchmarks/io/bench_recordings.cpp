// How fast canyon reads recordings, on one core, beside what it reads them with. For each recording in the
// data folder: every frame through Recording::read (decode, unusable points dropped), as MB/s of the file and
// points/s. For the ROS 1 bags, rosbag_storage's own raw message read alone (the library canyon uses: the floor
// of any reader built on it), interleaved with canyon's reads. Then odometry (gicp, 2 threads) straight from an
// lz4 and an uncompressed bag beside the same run from a directory of PCD files holding the same scans,
// opening included, interleaved. Those bags are long enough for opening and first reads to weigh as on a real
// recording: the lz4 bag's 5 scans played forth and back to 60 frames, written by rosbag_storage itself with
// fresh stamps.
// Usage: bench_recordings [DATA_DIR] [SECONDS_PER_MEASUREMENT]
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <ros/serialization.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "benchmarks/registration/data_root.hpp"
#include "core/io/recording.hpp"
#include "core/io/scan_io.hpp"
#include "core/io/sequence.hpp"
#include "core/odometry/run_sequence.hpp"
#include "cpu/cpu_backend.hpp"

namespace canyon::bench {

// A message whose serialised bytes are given, so that the benchmark can write a bag with rosbag_storage.
struct RawCloud {
  std::string bytes;
};

}  // namespace canyon::bench

namespace ros::message_traits {
template <>
struct MD5Sum<canyon::bench::RawCloud> {
  static const char* value() { return "1158d486dd51d683ce2f1be655c3c181"; }  // sensor_msgs/PointCloud2
  static const char* value(const canyon::bench::RawCloud&) { return value(); }
};
template <>
struct DataType<canyon::bench::RawCloud> {
  static const char* value() { return "sensor_msgs/PointCloud2"; }
  static const char* value(const canyon::bench::RawCloud&) { return value(); }
};
template <>
struct Definition<canyon::bench::RawCloud> {
  static const char* value() { return ""; }
  static const char* value(const canyon::bench::RawCloud&) { return value(); }
};
}  // namespace ros::message_traits

namespace ros::serialization {
template <>
struct Serializer<canyon::bench::RawCloud> {
  template <typename Stream>
  static void write(Stream& stream, const canyon::bench::RawCloud& m) {
    std::memcpy(stream.advance(uint32_t(m.bytes.size())), m.bytes.data(), m.bytes.size());
  }
  static uint32_t serializedLength(const canyon::bench::RawCloud& m) { return uint32_t(m.bytes.size()); }
};
}  // namespace ros::serialization

namespace canyon::bench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Pass {
  double seconds = 0.0;
  std::size_t points = 0, payload_bytes = 0;
};

// One pass over every frame of a freshly opened recording, so that no chunk is still cached from the last pass or
// from the opening's header-stamp pass (record stamps: the opening decodes nothing). The opening is not timed.
Pass read_all(const fs::path& path) {
  RecordingOptions options;
  options.record_stamps = true;
  const auto recording_ptr = open_recording(path, options);
  const Recording& recording = *recording_ptr;
  Pass p;
  const auto t = Clock::now();
  for (std::size_t i = 0; i < recording.size(); ++i) {
    ScanReadReport report;
    const PointCloud cloud = recording.read(i, &report);
    p.points += report.points_in_file;
  }
  p.seconds = seconds_since(t);
  return p;
}

// rosbag_storage's read of the same messages' bytes, nothing decoded (the bag opened before the clock starts).
Pass read_raw(const rosbag::Bag& bag) {
  rosbag::View view(bag);
  std::vector<uint8_t> buffer;
  Pass p;
  const auto t = Clock::now();
  for (const rosbag::MessageInstance& m : view) {
    buffer.resize(m.size());
    ros::serialization::OStream stream(buffer.data(), static_cast<uint32_t>(buffer.size()));
    m.write(stream);
    p.payload_bytes += buffer.size();
  }
  p.seconds = seconds_since(t);
  return p;
}

// A file's size, or the sum of a rosbag2 directory's files.
std::uintmax_t bytes_of(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_directory(path)) return fs::file_size(path, ec);
  std::uintmax_t n = 0;
  for (const auto& e : fs::directory_iterator(path)) n += e.is_regular_file() ? e.file_size() : 0;
  return n;
}

void bench_recording(const fs::path& path, double budget) {
  if (!fs::exists(path)) {
    std::printf("  %-44s (not in the data folder)\n", path.filename().c_str());
    return;
  }
  const auto recording = open_recording(path);
  const bool ros1 = path.extension() == ".bag";
  rosbag::Bag bag;
  if (ros1) bag.open(path.string());
  std::vector<double> canyon_s, raw_s;
  Pass pass, raw;
  const auto start = Clock::now();
  while (seconds_since(start) < budget || canyon_s.size() < 3) {
    pass = read_all(path);
    canyon_s.push_back(pass.seconds);
    if (ros1) {
      raw = read_raw(bag);
      raw_s.push_back(raw.seconds);
    }
  }
  const double file_mb = double(bytes_of(path)) / 1e6;
  const double t = median(canyon_s);
  std::printf("  %-44s %3zu frames %7.2f MB  %8.2f ms  %8.0f MB/s  %6.2f Mpoints/s", path.filename().c_str(),
              recording->size(), file_mb, 1e3 * t, file_mb / t, double(pass.points) / t / 1e6);
  if (ros1) {
    const double r = median(raw_s);
    std::printf("   rosbag_storage raw read %8.2f ms (%6.0f MB/s of messages)", 1e3 * r, double(raw.payload_bytes) / r / 1e6);
  }
  std::printf("\n");
}

struct OdometryTime {
  double open = 0.0, run = 0.0;
};

OdometryTime odometry_seconds(const fs::path& sequence_path) {
  OdometryTime out;
  auto t = Clock::now();
  const Sequence sequence = open_sequence(sequence_path);
  out.open = seconds_since(t);
  cpu::CpuBackend backend(2);
  OdometryParams params;
  params.method = "gicp";
  t = Clock::now();
  run_sequence(sequence, backend, params, {});
  out.run = seconds_since(t);
  return out;
}

// The source's messages forth and back, `frames` of them, 0.1 s apart, header stamps rewritten.
void write_long_bag(const fs::path& source, const fs::path& out, std::size_t frames,
                    rosbag::compression::CompressionType compression) {
  rosbag::Bag in(source.string());
  std::vector<std::string> scans;
  for (const rosbag::MessageInstance& m : rosbag::View(in)) {
    std::string bytes(m.size(), '\0');
    ros::serialization::OStream stream(reinterpret_cast<uint8_t*>(bytes.data()), uint32_t(bytes.size()));
    m.write(stream);
    scans.push_back(std::move(bytes));
  }
  rosbag::Bag bag(out.string(), rosbag::bagmode::Write);
  bag.setCompression(compression);
  const std::size_t period = 2 * (scans.size() - 1);
  for (std::size_t f = 0; f < frames; ++f) {
    const std::size_t k = f % period < scans.size() ? f % period : period - f % period;
    RawCloud msg{scans[k]};
    const ros::Time stamp(1700000000.0 + 0.1 * double(f));
    std::memcpy(msg.bytes.data() + 4, &stamp.sec, 4);  // header: seq, stamp.sec, stamp.nsec
    std::memcpy(msg.bytes.data() + 8, &stamp.nsec, 4);
    bag.write("/velodyne_points", stamp, msg);
  }
}

// Odometry from each bag and from PCD files of the same scans, taking turns in every round; the ratios are
// medians of each round's ratio, which the machine's load moves less than the times themselves.
void bench_odometry(const std::vector<fs::path>& bags, const fs::path& dir, double budget) {
  fs::create_directories(dir / "pcd");
  const auto recording = open_recording(bags[0]);
  std::string times;
  for (std::size_t i = 0; i < recording->size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06zu.pcd", i);
    write_pcd(dir / "pcd" / name, recording->read(i), PcdEncoding::kBinary);
    times += std::to_string(recording->stamps()[i]) + "\n";
  }
  FILE* f = std::fopen((dir / "pcd" / "times.txt").c_str(), "w");
  std::fputs(times.c_str(), f);
  std::fclose(f);
  std::vector<fs::path> sources = bags;
  sources.push_back(dir / "pcd");
  std::vector<std::vector<OdometryTime>> runs(sources.size());
  const auto start = Clock::now();
  while (seconds_since(start) < 2 * budget || runs[0].size() < 3) {
    for (std::size_t s = 0; s < sources.size(); ++s) runs[s].push_back(odometry_seconds(sources[s]));
  }
  std::printf("\nodometry (gicp, 2 threads, %zu frames), median of %zu interleaved rounds:  open + run = total\n",
              recording->size(), runs[0].size());
  for (std::size_t s = 0; s < sources.size(); ++s) {
    std::vector<double> open, run, total, ratio;
    for (std::size_t k = 0; k < runs[s].size(); ++k) {
      open.push_back(runs[s][k].open);
      run.push_back(runs[s][k].run);
      total.push_back(runs[s][k].open + runs[s][k].run);
      ratio.push_back(total.back() / (runs.back()[k].open + runs.back()[k].run));
    }
    const bool pcd = s + 1 == sources.size();
    std::printf("  %-38s %7.1f + %7.1f = %7.1f ms", pcd ? "PCD files (binary)" : sources[s].filename().c_str(),
                1e3 * median(open), 1e3 * median(run), 1e3 * median(total));
    if (!pcd) std::printf("   / PCD: %.3f (rounds %.3f-%.3f)", median(ratio), *std::min_element(ratio.begin(), ratio.end()),
                          *std::max_element(ratio.begin(), ratio.end()));
    std::printf("\n");
  }
}

}  // namespace
}  // namespace canyon::bench

int main(int argc, char** argv) {
  using namespace canyon::bench;
  const fs::path data = data_root(argc, argv);
  const double budget = argc > 2 ? std::atof(argv[2]) : 1.0;
  const fs::path tmp = fs::temp_directory_path() / "canyon_bench_recordings";
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const fs::path source = data / "velodyne_reference/bags/hdl32_pcap_lz4.bag";
  std::vector<fs::path> recordings;
  for (const char* sub : {"velodyne_reference/bags/hdl32_pair.bag", "velodyne_reference/bags/hdl32_pcap_lz4.bag",
                          "ros2_bags/hdl32_pcap_2scans.mcap", "ros2_bags/hdl32_pcap_1scan_zstd.mcap",
                          "ros2_bags/hdl32_pcap_2scans_sqlite3", "velodyne_ouster_pcaps/hdl32_example.pcap"}) {
    recordings.push_back(data / sub);
  }
  if (fs::exists(source)) {
    write_long_bag(source, tmp / "long_drive.bag", 60, rosbag::compression::LZ4);
    write_long_bag(source, tmp / "long_drive_uncompressed.bag", 60, rosbag::compression::Uncompressed);
    recordings.push_back(tmp / "long_drive.bag");
    recordings.push_back(tmp / "long_drive_uncompressed.bag");
  }
  std::printf("reading every frame, one core, median pass (file MB/s; points before dropping NaN/zero):\n");
  for (const fs::path& path : recordings) {
    try {
      bench_recording(path, budget);
    } catch (const std::exception& e) {
      std::printf("  %-44s %s\n", path.filename().c_str(), e.what());
    }
  }
  if (fs::exists(source)) bench_odometry({tmp / "long_drive.bag", tmp / "long_drive_uncompressed.bag"}, tmp, budget);
  fs::remove_all(tmp);
  return 0;
}
