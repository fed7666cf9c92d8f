// register and Odometry: the same calls as `canyon register` and `canyon odometry` (register_scans and
// Odometry::add_frame), with the GIL released while they run.
#include <pybind11/stl.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <nlohmann/json.hpp>

#include "core/odometry/odometry.hpp"
#include "core/odometry/register_scans.hpp"
#include "core/registration/methods.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "tools/backends/backend_factory.hpp"

namespace canyon::python {
namespace {

using namespace pybind11::literals;

// Keyword arguments are the keys of a --config file (summary.json's "parameters"), e.g.
// downsample={"leaf": 0.5}, max_correspondence_distance=2.0; unknown keys are InputErrors naming them.
OdometryParams params_from(const std::string& method, const py::kwargs& kwargs, const std::string& source) {
  OdometryParams params = defaults_for(method);
  if (!kwargs.empty()) {
    const auto text = py::module_::import("json").attr("dumps")(kwargs, "allow_nan"_a = false).cast<std::string>();
    update_from_json(params, nlohmann::json::parse(text), source);
  }
  validate(params);
  return params;
}

py::dict to_dict(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

std::unique_ptr<Backend> backend_for(const std::string& name, const std::string& method, int threads) {
  // The CLI's cap: beyond a few threads per hardware thread, OpenMP only adds stacks (10000 reserve gigabytes).
  const int most = 4 * int(std::max(1u, std::thread::hardware_concurrency()));
  if (threads < 0 || threads > most) {
    throw py::value_error("threads: 0 (OpenMP's default) to " + std::to_string(most) + ", got " + std::to_string(threads));
  }
  BackendKind kind = parse_backend_kind(name);
  // As the CLI's --backend auto: a method the CUDA backend lacks runs on the CPU.
  if (kind == BackendKind::kAuto && !runs_on(find_method(method), "cuda")) kind = BackendKind::kCpu;
  return make_backend(kind, threads);
}

RegistrationResult register_pair(py::handle target, py::handle source, const std::string& method, py::handle init,
                                 const std::string& backend_name, int threads, const py::kwargs& kwargs) {
  const OdometryParams params = params_from(method, kwargs, "canyon.register");
  const CloudArgument t(target, py::none(), "target"), s(source, py::none(), "source");
  const Eigen::Isometry3d guess = init.is_none() ? Eigen::Isometry3d::Identity() : pose_from(init, "init");
  const auto backend = backend_for(backend_name, method, threads);
  py::gil_scoped_release release;
  return register_scans(*backend, t.cloud(), s.cloud(), guess, params);
}

// The backend outlives the odometry (declared first); the lock keeps two Python threads out of one odometry.
class PythonOdometry {
 public:
  PythonOdometry(const std::string& method, const std::string& backend, int threads, const py::kwargs& kwargs)
      : backend_(backend_for(backend, method, threads)),
        odometry_(std::make_unique<Odometry>(*backend_, params_from(method, kwargs, "canyon.Odometry"))) {}

  FrameResult add_frame(py::handle points, py::handle times, std::optional<double> stamp) {
    const CloudArgument scan(points, times, "points");
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(mutex_);
    const Trajectory& done = odometry_->trajectory();
    // Without a stamp, frames are 0.1 s apart (10 Hz), as open_sequence's default period.
    const double t = stamp ? *stamp : done.empty() ? 0.0 : done.stamps.back() + 0.1;
    return odometry_->add_frame(scan.cloud(), t);
  }
  Trajectory trajectory() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return odometry_->trajectory();
  }
  const OdometryParams& params() const { return odometry_->params(); }

 private:
  std::unique_ptr<Backend> backend_;
  std::unique_ptr<Odometry> odometry_;
  std::mutex mutex_;
};

py::dict stage_times(const StageTimes& t) {
  py::dict d;
  for (int i = 0; i < int(kStageNames.size()); ++i) d[kStageNames[std::size_t(i)]] = stage_value(t, i);
  return d;
}

}  // namespace

void bind_registration(py::module_& m) {
  py::class_<RegistrationResult>(m, "RegistrationResult")
      .def_property_readonly("T_target_source", [](const RegistrationResult& r) { return to_array(r.T_target_source.matrix()); })
      .def_property_readonly("H", [](const RegistrationResult& r) { return to_array(r.H); },
                             "6x6 Gauss-Newton Hessian at the final pose, tangent order (rotation, translation)")
      .def_readonly("converged", &RegistrationResult::converged)
      .def_readonly("iterations", &RegistrationResult::iterations)
      .def_readonly("inliers", &RegistrationResult::inliers)
      .def_readonly("error", &RegistrationResult::error)
      .def_readonly("stop", &RegistrationResult::stop)
      .def_readonly("min_eigenvalue_rotation", &RegistrationResult::min_eigenvalue_rotation)
      .def_readonly("min_eigenvalue_translation", &RegistrationResult::min_eigenvalue_translation)
      .def_readonly("remapped_directions", &RegistrationResult::remapped_directions,
                    "directions of H the solver left at the guess (solution remapping)")
      .def("__repr__", [](const RegistrationResult& r) {
        return "RegistrationResult(converged=" + std::string(r.converged ? "True" : "False") +
               ", iterations=" + std::to_string(r.iterations) + ", inliers=" + std::to_string(r.inliers) + ")";
      });

  py::class_<FrameResult>(m, "FrameResult")
      .def_property_readonly("T_world_frame", [](const FrameResult& r) { return to_array(r.T_world_frame.matrix()); })
      .def_readonly("registration", &FrameResult::registration, "of this frame to its target (empty for the first)")
      .def_property_readonly("times", [](const FrameResult& r) { return stage_times(r.times); }, "ms per stage")
      .def_readonly("index", &FrameResult::index)
      .def_readonly("stamp", &FrameResult::stamp)
      .def_readonly("raw_points", &FrameResult::raw_points)
      .def_readonly("points", &FrameResult::points, "after the range filter and downsampling")
      .def_readonly("keyframe", &FrameResult::keyframe)
      .def_property_readonly("features", [](const FrameResult& r) {
        const FeatureCounts& f = r.features;
        return py::dict("sharp"_a = f.sharp, "less_sharp"_a = f.less_sharp, "flat"_a = f.flat, "less_flat"_a = f.less_flat);
      })
      .def_readonly("odometry_stop", &FrameResult::odometry_stop);

  m.def("register", &register_pair, "target"_a, "source"_a, "method"_a = "gicp", "init"_a = py::none(),
        "backend"_a = "cpu", "threads"_a = 0,
        "T_target_source of two scans (Scans or (N, 3) arrays), as `canyon register`; other keywords are config "
        "keys (downsample={'leaf': 0.5}, max_correspondence_distance=2.0, ...).");

  py::class_<PythonOdometry>(m, "Odometry", "Frame in, pose out, as `canyon odometry`; keywords are config keys.")
      .def(py::init<const std::string&, const std::string&, int, const py::kwargs&>(), "method"_a = "gicp",
           "backend"_a = "cpu", "threads"_a = 0)
      .def("add_frame", &PythonOdometry::add_frame, "points"_a, "times"_a = py::none(), "stamp"_a = py::none(),
           "Adds a scan (a Scan or (N, 3) points with optional (N,) times); stamp in seconds (default: 0.1 s after "
           "the last frame). A scan that cannot be used raises InputError and leaves the odometry unchanged.")
      .def_property_readonly("trajectory", [](PythonOdometry& o) { return to_array(o.trajectory()); }, "(N, 4, 4) float64")
      .def_property_readonly("stamps", [](PythonOdometry& o) {
        const std::vector<double> s = o.trajectory().stamps;
        return py::array_t<double>(py::ssize_t(s.size()), s.data());
      }, "(N,) float64 seconds")
      .def_property_readonly("params", [](const PythonOdometry& o) { return to_dict(to_json(o.params())); });
}

}  // namespace canyon::python
