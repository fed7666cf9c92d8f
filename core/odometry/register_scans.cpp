#include "core/odometry/register_scans.hpp"

#include "core/odometry/frame_step.hpp"
#include "core/types/error.hpp"

namespace canyon {
namespace {

template <typename Step>
auto about(const std::string& name, Step step) {
  try {
    return step();
  } catch (const InputError& e) {
    throw InputError(name + ": " + e.what());
  }
}

}  // namespace

RegistrationResult register_scans(Backend& backend, const PointCloud& target, const PointCloud& source,
                                  const Eigen::Isometry3d& initial_guess, const OdometryParams& params,
                                  const std::string& target_name, const std::string& source_name) {
  const FrameStep step(backend, params);
  const FrameOutcome t = about(target_name, [&] { return step.run(target, nullptr, Eigen::Isometry3d::Identity()); });
  const auto target_structure = step.target(*t.cloud);
  return about(source_name, [&] { return step.run(source, target_structure.get(), initial_guess).registration; });
}

}  // namespace canyon
