// canyon.eval: rpe, ape and kitti on trajectory files or (N, 4, 4) arrays, the same steps as `canyon eval`
// (read, association when both carry stamps, alignment, the metric), returning evo's statistics.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <optional>

#include "core/eval/alignment.hpp"
#include "core/eval/ape.hpp"
#include "core/eval/association.hpp"
#include "core/eval/camera_to_lidar.hpp"
#include "core/eval/kitti_metric.hpp"
#include "core/eval/rpe.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/types/error.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"

namespace canyon::python {
namespace {

using namespace pybind11::literals;
using namespace canyon::eval;

// A choice spelled as canyon spells it (to_string), as the CLI's flags take it.
template <typename Enum>
Enum parse(const std::string& value, std::initializer_list<Enum> choices, const std::string& what) {
  std::string known;
  for (Enum e : choices) {
    if (to_string(e) == value) return e;
    known += (known.empty() ? "" : ", ") + to_string(e);
  }
  throw py::value_error(what + ": '" + value + "' is none of " + known);
}

// What both trajectories are and how they are paired, as the flags common to the three metrics say.
struct Inputs {
  py::object ref, est, ref_stamps, est_stamps, calib;
  std::string format = "kitti", align = "none";
  std::size_t n_to_align = 0;
  AssociationOptions association;
};

// A file (str or os.PathLike) in `format`, or an array; `stamped` says whether it carries stamps.
Trajectory load(py::handle value, py::handle stamps, TrajectoryFormat format, const std::string& name, bool& stamped) {
  if (py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__")) {
    if (!stamps.is_none()) throw py::value_error(name + "_stamps: a file's stamps come from the file (TUM) or its lines (KITTI)");
    stamped = format == TrajectoryFormat::kTum;
    return read_trajectory(value.cast<std::filesystem::path>(), format);
  }
  stamped = !stamps.is_none();
  return trajectory_from(value, stamps, name);
}

// The CLI's load(): the camera-to-LiDAR move, association (stamps on both) or one pose per frame, alignment.
std::pair<Trajectory, Trajectory> prepare(const Inputs& in) {
  if (in.format != "kitti" && in.format != "tum") throw py::value_error("format: 'kitti' or 'tum', not '" + in.format + "'");
  const auto format = in.format == "tum" ? TrajectoryFormat::kTum : TrajectoryFormat::kKitti;
  const AlignmentMode align = parse(in.align, {AlignmentMode::kNone, AlignmentMode::kSe3, AlignmentMode::kSim3,
                                               AlignmentMode::kScale, AlignmentMode::kOrigin}, "align");
  const bool fitted = align == AlignmentMode::kSe3 || align == AlignmentMode::kSim3 || align == AlignmentMode::kScale;
  if (in.n_to_align > 0 && !fitted) throw py::value_error("n_to_align: needs align se3, sim3 or scale");
  bool ref_stamped = false, est_stamped = false;
  Trajectory reference = load(in.ref, in.ref_stamps, format, "ref", ref_stamped);
  Trajectory estimate = load(in.est, in.est_stamps, format, "est", est_stamped);
  if (ref_stamped != est_stamped) throw py::value_error("ref, est: stamps for both (TUM files, *_stamps arrays) or neither");
  if (!in.calib.is_none()) {
    reference = camera_to_lidar(reference, read_kitti_calibration(in.calib.cast<std::filesystem::path>()));
  }
  if (ref_stamped) {
    const Association match = associate(reference.stamps, estimate.stamps, in.association);
    reference = select_poses(reference, match.reference_indices);
    estimate = select_poses(estimate, match.estimate_indices);
  } else if (reference.size() != estimate.size()) {
    throw InputError("without stamps the trajectories pair frame by frame, but the reference has " +
                     std::to_string(reference.size()) + " poses and the estimate " + std::to_string(estimate.size()));
  }
  Trajectory aligned = align_trajectory(estimate, reference, align, in.n_to_align).aligned;
  return {std::move(reference), std::move(aligned)};
}

// evo's names (PE.get_all_statistics).
py::dict to_dict(const Statistics& s) {
  return py::dict("rmse"_a = s.rmse, "mean"_a = s.mean, "median"_a = s.median, "std"_a = s.std, "min"_a = s.min,
                  "max"_a = s.max, "sse"_a = s.sse);
}

py::list to_list(const std::vector<KittiBin>& bins, const char* center) {
  py::list out;
  for (const KittiBin& b : bins) {
    out.append(py::dict(py::arg(center) = b.center, "translation_error_percent"_a = double(b.translation_error) * 100.0,
                        "rotation_error_deg_per_100m"_a = double(b.rotation_error) * (180.0 / M_PI) * 100.0,
                        "segments"_a = b.segments));
  }
  return out;
}

PoseRelation relation_of(const std::string& name) {
  return parse(name, {PoseRelation::kTranslationPart, PoseRelation::kRotationPart, PoseRelation::kFull,
                      PoseRelation::kAngleDeg, PoseRelation::kAngleRad, PoseRelation::kPointDistance}, "relation");
}

Inputs inputs(py::object ref, py::object est, std::string format, py::object ref_stamps, py::object est_stamps,
              std::string align, std::size_t n_to_align, double t_max_diff, double t_offset, py::object calib) {
  if (!(t_max_diff >= 0.0) || !std::isfinite(t_max_diff)) throw py::value_error("t_max_diff: 0 s or more, finite");
  if (!std::isfinite(t_offset)) throw py::value_error("t_offset: finite seconds");
  return {std::move(ref), std::move(est), std::move(ref_stamps), std::move(est_stamps), std::move(calib),
          std::move(format), std::move(align), n_to_align, {t_max_diff, t_offset}};
}

}  // namespace

void bind_eval(py::module_& e) {
  e.doc() = "Trajectory metrics as `canyon eval` computes them (evo's RPE and APE, the KITTI devkit's drift).";
  const char* common = "ref and est are trajectory files (format kitti or tum) or (N, 4, 4) arrays with optional "
                       "ref_stamps/est_stamps; stamps on both associate them as evo does (t_max_diff, t_offset).";

  e.def("rpe", [](py::object ref, py::object est, double delta, const std::string& delta_unit, const std::string& relation,
                  bool all_pairs, bool pairs_from_reference, std::string format, py::object ref_stamps,
                  py::object est_stamps, std::string align, std::size_t n_to_align, double t_max_diff, double t_offset,
                  py::object calib) {
    if (!(delta > 0.0) || !std::isfinite(delta)) throw py::value_error("delta: must be a positive, finite number");
    RpeOptions options;
    options.pairs.delta = delta;
    options.pairs.unit = parse(delta_unit, {DeltaUnit::kFrames, DeltaUnit::kMeters, DeltaUnit::kDegrees, DeltaUnit::kRadians},
                               "delta_unit");
    options.pairs.all_pairs = all_pairs;
    options.pairs_from_reference = pairs_from_reference;
    options.relation = relation_of(relation);
    const auto [reference, estimate] = prepare(inputs(ref, est, format, ref_stamps, est_stamps, align, n_to_align,
                                                      t_max_diff, t_offset, calib));
    Statistics s;
    {
      py::gil_scoped_release release;  // all pairs over meters or degrees is quadratic in the poses
      s = relative_pose_error(reference, estimate, options).statistics;
    }
    return to_dict(s);
  }, "ref"_a, "est"_a, "delta"_a = 1.0, "delta_unit"_a = "frames", "relation"_a = "trans_part", "all_pairs"_a = false,
     "pairs_from_reference"_a = false, "format"_a = "kitti", "ref_stamps"_a = py::none(), "est_stamps"_a = py::none(),
     "align"_a = "none", "n_to_align"_a = 0, "t_max_diff"_a = 0.01, "t_offset"_a = 0.0, "calib"_a = py::none(), common);

  e.def("ape", [](py::object ref, py::object est, const std::string& relation, std::string format, py::object ref_stamps,
                  py::object est_stamps, std::string align, std::size_t n_to_align, double t_max_diff, double t_offset,
                  py::object calib) {
    const PoseRelation r = relation_of(relation);
    const auto [reference, estimate] = prepare(inputs(ref, est, format, ref_stamps, est_stamps, align, n_to_align,
                                                      t_max_diff, t_offset, calib));
    return to_dict(absolute_pose_error(reference, estimate, r).statistics);
  }, "ref"_a, "est"_a, "relation"_a = "trans_part", "format"_a = "kitti", "ref_stamps"_a = py::none(),
     "est_stamps"_a = py::none(), "align"_a = "none", "n_to_align"_a = 0, "t_max_diff"_a = 0.01, "t_offset"_a = 0.0,
     "calib"_a = py::none(), common);

  e.def("kitti", [](py::object ref, py::object est, std::string format, py::object ref_stamps, py::object est_stamps,
                    std::string align, std::size_t n_to_align, double t_max_diff, double t_offset, py::object calib) {
    const auto [reference, estimate] = prepare(inputs(ref, est, format, ref_stamps, est_stamps, align, n_to_align,
                                                      t_max_diff, t_offset, calib));
    const KittiResult r = kitti_odometry_error(reference, estimate);
    const double deg_per_m = double(r.rotation_error) * (180.0 / M_PI);
    return py::dict("translation_error_percent"_a = double(r.translation_error) * 100.0,
                    "rotation_error_deg_per_m"_a = deg_per_m, "rotation_error_deg_per_100m"_a = deg_per_m * 100.0,
                    "segments"_a = r.segments.size(), "translation_statistics"_a = to_dict(r.translation_statistics),
                    "rotation_statistics"_a = to_dict(r.rotation_statistics),
                    "by_length"_a = to_list(r.by_length, "length_m"), "by_speed"_a = to_list(r.by_speed, "speed_m_per_s"));
  }, "ref"_a, "est"_a, "format"_a = "kitti", "ref_stamps"_a = py::none(), "est_stamps"_a = py::none(),
     "align"_a = "none", "n_to_align"_a = 0, "t_max_diff"_a = 0.01, "t_offset"_a = 0.0, "calib"_a = py::none(),
     (std::string("The KITTI devkit's drift over 100..800 m segments (t_err in %, r_err in deg/m). ") + common).c_str());
}

}  // namespace canyon::python
