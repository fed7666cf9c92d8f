#pragma once
// The OpenMP backend. Every result is bit-identical for any thread count.
#include "core/backend/backend.hpp"

namespace canyon::cpu {

class CpuBackend final : public Backend {
 public:
  // threads <= 0: OpenMP's default (OMP_NUM_THREADS or the core count).
  explicit CpuBackend(int threads = 0);
  std::string name() const override { return "cpu"; }
  int threads() const { return threads_; }
  int host_threads() const override { return threads_; }

  std::unique_ptr<BackendCloud> upload(const PointCloud& cloud) override;
  std::unique_ptr<BackendCloud> upload_sweep(const PointCloud& sweep) override;
  std::unique_ptr<BackendCloud> deskew(const BackendCloud& sweep, const DeskewTable& table) override;
  PointCloud download(const BackendCloud& cloud) override;
  std::unique_ptr<BackendCloud> downsample(const BackendCloud& cloud, const DownsampleParams& params) override;
  void estimate_covariances(BackendCloud& cloud, const CovarianceParams& params) override;
  std::unique_ptr<BackendTarget> build_target(const std::vector<TargetPart>& parts,
                                              const TargetParams& params) override;
  LinearSystem6 linearize(const BackendTarget& target, const BackendCloud& source, const Rigidf& T_target_source,
                          const CorrespondenceParams& params) override;

 private:
  int threads_;
};

}  // namespace canyon::cpu
