// NDT's linearisation over a voxel map, textually included by cpu/linearize.cpp (the baseline build) and by
// cpu/linearize_avx2.cpp (the same code for AVX2 CPUs, in namespace avx2), so both compile one source.
// Needs cpu/fixed_chunk_reduce.hpp, cpu/voxel_pairs.hpp and core/math/ndt_factor.hpp included before it.

LinearSystem6 linearize_ndt(const GaussianVoxelMap& map, const PointCloud& source, const Rigidf& T,
                            const VoxelSearch& search, const CorrespondenceParams& params, int threads) {
  struct Point {
    Vec3f moved;
    NdtPointDerivatives derivatives;
  };
  const bool hessian = params.ndt_hessian;
  const float inv = 1.0f / map.resolution;
  const auto prepare = [&](int64_t i, Vec3f moved) {
    return Point{moved, ndt_point_derivatives(params.ndt_derivatives, source.points[i], hessian)};
  };
  const auto add = [&](const Point& p, uint32_t v, LinearSystem6& acc) {
    accumulate_ndt_factor(p.moved, p.derivatives, map.means[v], map.covariances[v], params.ndt_constants, hessian,
                          acc);
  };
  return fixed_chunk_reduce(int64_t(source.size()), threads, [&](int64_t i, LinearSystem6& acc) {
    add_voxel_pairs(map, inv, source, T, search, i, prepare, add, acc);
  });
}
