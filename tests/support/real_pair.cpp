#include "tests/support/real_pair.hpp"

#include <fstream>
#include <stdexcept>

#include "core/io/scan_io.hpp"
#include "core/io/trajectory_io.hpp"
#include "tests/support/test_data.hpp"

namespace canyon::test {

Eigen::Isometry3d read_matrix4(const std::filesystem::path& path) { return read_transform(path, "reference"); }

RealPair load_real_pair(bool ply) {
  const auto d = data_dir();
  RealPair p;
  if (ply) {
    p.target = read_scan(d / "small_gicp_pair/target.ply");
    p.source = read_scan(d / "small_gicp_pair/source.ply");
  } else {
    p.target = read_scan(d / "fast_gicp_pair/251370668.pcd");
    p.source = read_scan(d / "fast_gicp_pair/251371071.pcd");
  }
  p.fast_gicp_reference = read_matrix4(d / "fast_gicp_pair/relative.txt");
  p.small_gicp_reference = read_matrix4(d / "small_gicp_pair/T_target_source.txt");
  return p;
}

}  // namespace canyon::test
