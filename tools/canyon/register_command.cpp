// canyon register TARGET SOURCE: one registration, printing T_target_source and its diagnostics.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/io/scan_io.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/odometry/register_scans.hpp"
#include "core/types/error.hpp"
#include "tools/canyon/commands.hpp"
#include "tools/canyon/pipeline_options.hpp"

namespace canyon::cli {
namespace {

struct RegisterOptions {
  std::string target, source, init;
  bool json = false;
  PipelineOptions pipeline;
};

int run(const RegisterOptions& o) {
  const OdometryParams params = resolve_params(o.pipeline);
  auto backend = make_backend(o.pipeline);
  const PointCloud target = read_scan_warn(o.target);
  const PointCloud source = read_scan_warn(o.source);
  const Eigen::Isometry3d init = o.init.empty() ? Eigen::Isometry3d::Identity() : read_transform(o.init, "--init");
  const RegistrationResult r =
      register_scans(*backend, target, source, init, params, "target scan " + o.target, "source scan " + o.source);
  const Eigen::Matrix4d& M = r.T_target_source.matrix();
  if (o.json) {
    nlohmann::json j;
    j["T_target_source"] = nlohmann::json::array();
    for (int i = 0; i < 4; ++i) j["T_target_source"].push_back({M(i, 0), M(i, 1), M(i, 2), M(i, 3)});
    j["method"] = params.method;
    j["backend"] = backend->name();
    j["converged"] = r.converged;
    j["iterations"] = r.iterations;
    j["inliers"] = r.inliers;
    j["error"] = r.error;
    j["min_eigenvalue_rotation"] = r.min_eigenvalue_rotation;
    j["min_eigenvalue_translation"] = r.min_eigenvalue_translation;
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("T_target_source (%s, %s backend):\n", params.method.c_str(), backend->name().c_str());
  for (int i = 0; i < 4; ++i) std::printf("  %12.8f %12.8f %12.8f %12.8f\n", M(i, 0), M(i, 1), M(i, 2), M(i, 3));
  std::printf("converged %s after %d iterations, %zu correspondences, error %.6g\n", r.converged ? "yes" : "NO",
              r.iterations, r.inliers, r.error);
  std::printf("translation %.4f m, rotation %.4f deg\n", r.T_target_source.translation().norm(),
              rotation_angle(r.T_target_source) * 180.0 / M_PI);
  std::printf("degeneracy: smallest eigenvalue of H, rotation block %.4g, translation block %.4g\n",
              r.min_eigenvalue_rotation, r.min_eigenvalue_translation);
  return 0;
}

}  // namespace

Command add_register_command(CLI::App& app) {
  auto o = std::make_shared<RegisterOptions>();
  CLI::App* sub = app.add_subcommand("register", "register SOURCE to TARGET and print T_target_source");
  sub->add_option("target", o->target, "target scan")->required();
  sub->add_option("source", o->source, "source scan")->required();
  sub->add_option("--init", o->init, "initial T_target_source: a file with a 4x4 or 3x4 matrix");
  sub->add_flag("--json", o->json, "print JSON");
  add_pipeline_options(*sub, o->pipeline);
  return [o] { return run(*o); };
}

}  // namespace canyon::cli
