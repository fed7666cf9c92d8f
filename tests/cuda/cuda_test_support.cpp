#include "tests/cuda/cuda_test_support.hpp"

#include <cstdio>

#include "tests/support/real_pair.hpp"
#include "tests/support/synthetic_scene.hpp"
#include "tests/support/test_data.hpp"

namespace canyon::test {

std::vector<NamedScan> parity_scans() {
  std::vector<NamedScan> scans;
  const SyntheticScene scene = make_street_scene(3);
  SweepParams sweep;
  sweep.range_noise = 0.01;
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.translation() = Eigen::Vector3d(0.8, 0.05, 0.0);
  moved.linear() = Eigen::AngleAxisd(2.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  scans.push_back({"synthetic sweep 0", scan_scene(scene, Eigen::Isometry3d::Identity(), sweep)});
  sweep.seed = 2;
  scans.push_back({"synthetic sweep 1", scan_scene(scene, moved, sweep)});
  if (!data_dir().empty() && std::filesystem::exists(data_dir() / "fast_gicp_pair")) {
    RealPair pair = load_real_pair();
    scans.push_back({"HDL-32E 251370668", std::move(pair.target)});
    scans.push_back({"HDL-32E 251371071", std::move(pair.source)});
  } else {
    std::printf("CANYON_DATA has no fast_gicp_pair: parity on synthetic sweeps only\n");
  }
  return scans;
}

PointCloud lattice_with_duplicates() {
  PointCloud c;
  for (int x = -15; x <= 15; ++x)
    for (int y = -15; y <= 15; ++y)
      for (int z = 0; z < 4; ++z)
        for (int copy = 0; copy < 2; ++copy) c.points.push_back({0.25f * x, 0.25f * y, 0.25f * z});
  return c;
}

double relative_frobenius(const Sym3f& a, const Sym3f& b) {
  auto sq = [](const Sym3f& s) {
    return double(s.xx) * s.xx + double(s.yy) * s.yy + double(s.zz) * s.zz +
           2.0 * (double(s.xy) * s.xy + double(s.xz) * s.xz + double(s.yz) * s.yz);
  };
  const Sym3f d{a.xx - b.xx, a.xy - b.xy, a.xz - b.xz, a.yy - b.yy, a.yz - b.yz, a.zz - b.zz};
  const double nb = std::sqrt(sq(b));
  return nb > 0 ? std::sqrt(sq(d)) / nb : std::sqrt(sq(d));
}

}  // namespace canyon::test
