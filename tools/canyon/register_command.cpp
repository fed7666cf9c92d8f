// canyon register TARGET SOURCE: one registration, printing T_target_source and its diagnostics. TARGET may be a
// recording (a bag, a pcap): then SOURCE is left out and --frames picks its two scans.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/io/recording.hpp"
#include "core/io/scan_io.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/odometry/register_scans.hpp"
#include "core/types/error.hpp"
#include "tools/canyon/commands.hpp"
#include "tools/canyon/pipeline_options.hpp"
#include "tools/canyon/recording_options.hpp"

namespace canyon::cli {
namespace {

struct RegisterOptions {
  std::string target, source, init;
  std::vector<std::size_t> frames{0, 1};
  bool json = false;
  PipelineOptions pipeline;
  RecordingOptions recording;
};

struct ScanPair {
  PointCloud target, source;
  std::string target_name, source_name;
};

ScanPair read_pair(const RegisterOptions& o) {
  if (!is_recording(o.target)) {
    if (o.source.empty()) throw InputError("canyon register: SOURCE is needed unless TARGET is a recording");
    return {read_scan_warn(o.target), read_scan_warn(o.source), o.target, o.source};
  }
  if (!o.source.empty()) throw InputError("canyon register: a recording gives both scans; pick them with --frames");
  const auto recording = open_recording(o.target, o.recording);
  print_recording_warnings(*recording, "register");
  return {recording->read(o.frames[0]), recording->read(o.frames[1]), recording->frame_name(o.frames[0]),
          recording->frame_name(o.frames[1])};
}

int run(const RegisterOptions& o) {
  const OdometryParams params = resolve_params(o.pipeline);
  auto backend = make_backend(o.pipeline);
  const ScanPair scans = read_pair(o);
  const Eigen::Isometry3d init = o.init.empty() ? Eigen::Isometry3d::Identity() : read_transform(o.init, "--init");
  const RegistrationResult r = register_scans(*backend, scans.target, scans.source, init, params,
                                              "target scan " + scans.target_name, "source scan " + scans.source_name);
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
    j["remapped_directions"] = r.remapped_directions;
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
  if (r.remapped_directions > 0) {
    std::printf("%d direction(s) of H too weak to solve: held at the initial guess (solver.degeneracy_ratio)\n",
                r.remapped_directions);
  }
  return 0;
}

}  // namespace

Command add_register_command(CLI::App& app) {
  auto o = std::make_shared<RegisterOptions>();
  CLI::App* sub = app.add_subcommand("register", "register SOURCE to TARGET and print T_target_source");
  sub->add_option("target", o->target, "target scan, or a recording (bag, MCAP, pcap) holding both")->required();
  sub->add_option("source", o->source, "source scan (not with a recording)");
  sub->add_option("--frames", o->frames, "with a recording: the target's and the source's frame index")
      ->expected(2)
      ->capture_default_str();
  sub->add_option("--init", o->init, "initial T_target_source: a file with a 4x4 or 3x4 matrix");
  sub->add_flag("--json", o->json, "print JSON");
  add_pipeline_options(*sub, o->pipeline);
  add_recording_options(*sub, o->recording);
  return [o] { return run(*o); };
}

}  // namespace canyon::cli
