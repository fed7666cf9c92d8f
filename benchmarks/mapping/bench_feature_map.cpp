// The LOAM family's scan-to-map search, canyon's FeatureMap against what loam_velodyne, A-LOAM and F-LOAM do
// every mapping frame: build a pcl::KdTreeFLANN over the sub-map and nearestKSearch(5) per query point.
//
// Data: a simulated HDL-32E drive (canyon preset, no motion distortion). Each frame's points go to the world
// with the simulator's pose, are voxel-filtered at 0.4 m and inserted into the map as surfaces; at each
// requested map length (in frames) the next frame's filtered points are the queries, against
// loam_velodyne's 5x5x5 cube window around that frame's pose. Both sides search the same sub-map, so apart
// from distance ties they must find the same five points whenever the fifth lies within 1 m.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/mapping/feature_map.hpp"
#include "tools/sim/simulator.hpp"
#ifdef CANYON_BENCH_HAVE_PCL
#include "benchmarks/mapping/pcl_knn.hpp"
#endif

namespace {

using canyon::Vec3f;
using canyon::mapping::FeatureClass;
using canyon::mapping::FeatureMap;
using canyon::mapping::FeatureMapParams;
using Clock = std::chrono::steady_clock;

constexpr int kK = 5;
constexpr float kGate = 1.0f;  // LOAM's "5th neighbour closer than 1 m^2"
constexpr FeatureClass kSurface = FeatureClass::kSurface;

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// The best of several runs: on a shared machine the other runs mostly measure the neighbours.
double best(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

std::vector<Vec3f> to_world(const std::vector<Vec3f>& pts, const Eigen::Isometry3d& T) {
  std::vector<Vec3f> out;
  out.reserve(pts.size());
  for (const Vec3f& p : pts) {
    const Eigen::Vector3d w = T * Eigen::Vector3d(p.x, p.y, p.z);
    out.push_back({float(w.x()), float(w.y()), float(w.z())});
  }
  return out;
}

// PCL's VoxelGrid (mean per leaf) by way of an empty map, which keeps exactly that.
std::vector<Vec3f> voxel_filter(const std::vector<Vec3f>& pts, float leaf) {
  FeatureMapParams p;
  p.surface_leaf = leaf;
  FeatureMap scratch(p);
  scratch.insert(kSurface, pts, Eigen::Isometry3d::Identity());
  return scratch.points(kSurface);
}

// The window written out: cube floor((v + 25) / 50) per axis within 2 of the sensor's (loam_velodyne without
// its field-of-view test), so PCL gets the very sub-map that the map searches.
std::vector<Vec3f> window_points(const std::vector<Vec3f>& all, const Eigen::Vector3d& sensor, float cube) {
  const auto c = [cube](double v) { return int(std::floor((v + 0.5 * cube) / cube)); };
  std::vector<Vec3f> out;
  for (const Vec3f& p : all)
    if (std::abs(c(p.x) - c(sensor.x())) <= 2 && std::abs(c(p.y) - c(sensor.y())) <= 2 &&
        std::abs(c(p.z) - c(sensor.z())) <= 2)
      out.push_back(p);
  return out;
}

struct Knn {
  std::vector<int> count;
  std::vector<Vec3f> points;  // kK per query
  std::vector<float> d2;
};

// All queries on `threads` threads; returns the time in ms.
double canyon_queries(const FeatureMap& map, const std::vector<Vec3f>& queries, int threads, Knn& out) {
  const int n = int(queries.size());
  out.count.assign(n, 0);
  out.points.assign(std::size_t(n) * kK, Vec3f{0, 0, 0});
  out.d2.assign(std::size_t(n) * kK, -1.0f);
  const auto t0 = Clock::now();
#pragma omp parallel for num_threads(threads) schedule(static, 64)
  for (int i = 0; i < n; ++i)
    out.count[i] = map.nearest(kSurface, queries[i], kK, kGate, &out.points[std::size_t(i) * kK],
                               &out.d2[std::size_t(i) * kK]);
  return ms_since(t0);
}

bool less_xyz(const Vec3f& a, const Vec3f& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_feature_map: the LOAM scan-to-map 5-NN search, canyon's FeatureMap against PCL's KdTreeFLANN"};
  std::vector<std::size_t> lengths = {50, 100, 200, 300};
  uint64_t seed = 1;
  int repeats = 7;
  app.add_option("--lengths", lengths, "map lengths in frames, one table row each")->capture_default_str();
  app.add_option("--seed", seed, "simulation seed")->capture_default_str();
  app.add_option("--repeats", repeats, "timed runs per measurement (the best is printed)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  std::sort(lengths.begin(), lengths.end());
  if (lengths.empty() || lengths.front() == 0 || repeats < 1) {
    std::fprintf(stderr, "bench_feature_map: need positive lengths and repeats\n");
    return 2;
  }

  canyon::sim::SimulationOptions options;
  options.preset = canyon::sim::Preset::kCanyon;
  options.frames = lengths.back() + 1;
  options.seed = seed;
  options.distortion = false;  // a deskewed map, as the originals' mapping stage sees it
  canyon::sim::Simulation simulation(options);

  FeatureMapParams params;  // loam_velodyne's surface leaf, 50 m cubes, 5x5x5 window (no FOV test here)
  FeatureMap map(params);

  std::printf("HDL-32E, canyon preset, seed %llu; surfaces at a %.1f m leaf; %d-NN within %.0f m; best of %d runs\n",
              (unsigned long long)seed, params.surface_leaf, kK, std::sqrt(kGate), repeats);
#ifndef CANYON_BENCH_HAVE_PCL
  std::printf("(PCL not found at configure time: PCL columns skipped)\n");
#endif
  std::printf("%6s %8s %8s %8s | %9s %9s %9s | %9s %9s %9s | %7s %7s | %7s\n", "frames", "map pts", "window",
              "queries", "insert ms", "query 1T", "query 2T", "PCL build", "PCL q 1T", "PCL q 2T", "ratio1T",
              "ratio2T", "match %");

  std::vector<double> insert_ms;
  std::size_t row = 0;
  for (std::size_t k = 0; k <= lengths.back(); ++k) {
    const canyon::sim::Frame frame = simulation.simulate_frame(k);
    const Eigen::Isometry3d& pose = frame.record.pose;
    const std::vector<Vec3f> scan = voxel_filter(to_world(frame.cloud.points, pose), params.surface_leaf);

    if (row < lengths.size() && k == lengths[row]) {
      map.set_window(pose);
      Knn ours;
      std::vector<double> t1, t2;
      for (int r = 0; r < repeats; ++r) {
        t2.push_back(canyon_queries(map, scan, 2, ours));
        t1.push_back(canyon_queries(map, scan, 1, ours));
      }
      const std::vector<Vec3f> window = window_points(map.points(kSurface), pose.translation(), params.cube);
      if (window.size() != map.window_size(kSurface))
        std::fprintf(stderr, "warning: window of %zu points, the map says %zu\n", window.size(),
                     map.window_size(kSurface));
      // Mean insert time over the (up to) ten frames before this row.
      const std::vector<double> recent(insert_ms.end() - std::min<std::size_t>(10, insert_ms.size()), insert_ms.end());
      double mean_insert = 0;
      for (double t : recent) mean_insert += t / double(recent.size());
      std::printf("%6zu %8zu %8zu %8zu | %9.2f %9.2f %9.2f |", k, map.size(kSurface), window.size(), scan.size(),
                  mean_insert, best(t1), best(t2));

#ifdef CANYON_BENCH_HAVE_PCL
      std::vector<float> map_xyz, query_xyz;
      for (const Vec3f& p : window) map_xyz.insert(map_xyz.end(), {p.x, p.y, p.z});
      for (const Vec3f& q : scan) query_xyz.insert(query_xyz.end(), {q.x, q.y, q.z});
      std::vector<double> pb, p1, p2;
      std::vector<int> idx;
      std::vector<float> pd2;
      for (int r = 0; r < repeats; ++r) {
        const canyon::bench::PclKnnTimes t = canyon::bench::pcl_knn(map_xyz, query_xyz, kK, {1, 2}, idx, pd2);
        pb.push_back(t.build_ms);
        p1.push_back(t.query_ms[0]);
        p2.push_back(t.query_ms[1]);
      }
      // Same neighbours: among queries where either side has its 5th within the gate, both must, with the
      // same five points (compared as sets: equal distances may come in either order).
      std::size_t either = 0, same = 0;
      for (std::size_t i = 0; i < scan.size(); ++i) {
        const bool ours5 = ours.count[i] == kK;
        const bool pcl5 = idx[i * kK + kK - 1] >= 0 && pd2[i * kK + kK - 1] < kGate;
        if (!ours5 && !pcl5) continue;
        ++either;
        if (!ours5 || !pcl5) continue;
        std::vector<Vec3f> a(ours.points.begin() + i * kK, ours.points.begin() + (i + 1) * kK), b;
        for (int j = 0; j < kK; ++j) b.push_back(window[idx[i * kK + j]]);
        std::sort(a.begin(), a.end(), less_xyz);
        std::sort(b.begin(), b.end(), less_xyz);
        same += std::equal(a.begin(), a.end(), b.begin(),
                           [](const Vec3f& u, const Vec3f& v) { return u.x == v.x && u.y == v.y && u.z == v.z; });
      }
      const double pcl1 = best(pb) + best(p1), pcl2 = best(pb) + best(p2);
      std::printf(" %9.2f %9.2f %9.2f | %7.1f %7.1f | %7.2f\n", best(pb), best(p1), best(p2),
                  pcl1 / best(t1), pcl2 / best(t2), either ? 100.0 * double(same) / double(either) : 100.0);
#else
      std::printf(" %9s %9s %9s | %7s %7s | %7s\n", "-", "-", "-", "-", "-", "-");
#endif
      std::fflush(stdout);
      ++row;
    }

    const auto t0 = Clock::now();
    map.insert(kSurface, scan, pose);
    insert_ms.push_back(ms_since(t0));
  }
  std::printf("insert: mean over the 10 inserts before the row (one filtered frame each, into the growing map);\n"
              "ratio: PCL (build + queries) / canyon queries, at 1 and 2 threads; match: same 5 neighbours among\n"
              "queries where either side finds its 5th within 1 m\n");
  return 0;
}
