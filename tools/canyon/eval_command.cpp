// canyon eval rpe|ape|kitti: evo's relative and absolute pose errors and the KITTI devkit's drift metric
// on a reference and an estimate trajectory, as a table or (--json) one JSON object.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/eval/alignment.hpp"
#include "core/eval/ape.hpp"
#include "core/eval/association.hpp"
#include "core/eval/camera_to_lidar.hpp"
#include "core/eval/kitti_metric.hpp"
#include "core/eval/rpe.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/types/error.hpp"
#include "tools/canyon/commands.hpp"
#include "tools/canyon/pipeline_options.hpp"

namespace canyon::cli {
namespace {

using namespace canyon::eval;

const std::map<std::string, TrajectoryFormat> kFormats{{"kitti", TrajectoryFormat::kKitti},
                                                      {"tum", TrajectoryFormat::kTum}};
const std::map<std::string, DeltaUnit> kDeltaUnits{{"frames", DeltaUnit::kFrames},
                                                   {"meters", DeltaUnit::kMeters},
                                                   {"degrees", DeltaUnit::kDegrees},
                                                   {"radians", DeltaUnit::kRadians}};
const std::map<std::string, AlignmentMode> kAlignModes{{"none", AlignmentMode::kNone},   {"se3", AlignmentMode::kSe3},
                                                       {"sim3", AlignmentMode::kSim3},   {"scale", AlignmentMode::kScale},
                                                       {"origin", AlignmentMode::kOrigin}};
const std::map<std::string, PoseRelation> kRelations{{"trans_part", PoseRelation::kTranslationPart},
                                                     {"rot_part", PoseRelation::kRotationPart},
                                                     {"full", PoseRelation::kFull},
                                                     {"angle_deg", PoseRelation::kAngleDeg},
                                                     {"angle_rad", PoseRelation::kAngleRad},
                                                     {"point_distance", PoseRelation::kPointDistance}};

// What the command line gave, choices still spelled as typed.
struct EvalFlags {
  std::string metric;
  std::string reference_path;
  std::string estimate_path;
  std::string calibration_path;
  std::string format = "kitti";
  double delta = 1.0;
  std::string delta_unit = "frames";
  bool all_pairs = false;
  bool pairs_from_reference = false;
  std::string align = "none";
  std::size_t n_to_align = 0;
  std::string relation = "trans_part";
  AssociationOptions association;
  bool json = false;
};

struct EvalArgs {
  std::string metric;
  std::string reference_path;
  std::string estimate_path;
  std::string calibration_path;
  TrajectoryFormat format = TrajectoryFormat::kKitti;
  RpeOptions rpe;
  PoseRelation relation = PoseRelation::kTranslationPart;
  AlignmentMode align = AlignmentMode::kNone;
  std::size_t n_to_align = 0;
  AssociationOptions association;
  bool json = false;
};

EvalArgs resolve(const EvalFlags& f) {
  EvalArgs a;
  a.metric = f.metric;
  a.reference_path = f.reference_path;
  a.estimate_path = f.estimate_path;
  a.calibration_path = f.calibration_path;
  a.format = kFormats.at(f.format);
  a.rpe.pairs.delta = f.delta;
  a.rpe.pairs.unit = kDeltaUnits.at(f.delta_unit);
  a.rpe.pairs.all_pairs = f.all_pairs;
  a.rpe.pairs_from_reference = f.pairs_from_reference;
  a.relation = kRelations.at(f.relation);
  a.align = kAlignModes.at(f.align);
  a.n_to_align = f.n_to_align;
  a.association = f.association;
  a.json = f.json;
  return a;
}

struct Inputs {
  Trajectory reference;
  Trajectory estimate;
  std::size_t reference_poses = 0;
  std::size_t estimate_poses = 0;
  bool associated = false;  // by timestamp (TUM); KITTI files pair frame by frame
  Alignment alignment;
};

// Runs `step`, naming the two files in any InputError it throws.
template <typename Step>
auto about_files(const EvalArgs& a, Step step) {
  try {
    return step();
  } catch (const InputError& e) {
    throw InputError("reference " + a.reference_path + ", estimate " + a.estimate_path + ": " + e.what());
  }
}

// A flag that the chosen metric or format does not read is an error rather than silently ignored.
void check_flags(const CLI::App& sub, const EvalArgs& a) {
  const auto refuse = [&](const char* flag, const char* metrics) {
    if (sub.count(flag) > 0) throw InputError(std::string(flag) + " applies to " + metrics + " only, not to " + a.metric);
  };
  if (a.metric != "rpe") {
    for (const char* flag : {"--delta", "--delta-unit", "--all-pairs", "--pairs-from-reference"}) refuse(flag, "rpe");
  } else if (!(a.rpe.pairs.delta > 0.0) || !std::isfinite(a.rpe.pairs.delta)) {
    std::ostringstream value;
    value << a.rpe.pairs.delta;
    throw InputError("--delta " + value.str() + ": must be a positive, finite number");
  }
  if (a.metric == "kitti") refuse("--relation", "rpe and ape");
  if (a.format != TrajectoryFormat::kTum) {
    for (const char* flag : {"--t-max-diff", "--t-offset"}) refuse(flag, "--format tum (KITTI files carry no stamps)");
  }
  const bool fitted = a.align == AlignmentMode::kSe3 || a.align == AlignmentMode::kSim3 || a.align == AlignmentMode::kScale;
  if (sub.count("--n-to-align") > 0 && !fitted) throw InputError("--n-to-align needs --align se3, sim3 or scale");
}

Inputs load(const EvalArgs& a) {
  Inputs in;
  Trajectory reference = read_trajectory(a.reference_path, a.format);
  Trajectory estimate = read_trajectory(a.estimate_path, a.format);
  in.reference_poses = reference.size();
  in.estimate_poses = estimate.size();
  if (!a.calibration_path.empty()) reference = camera_to_lidar(reference, read_kitti_calibration(a.calibration_path));
  about_files(a, [&] {
    if (a.format == TrajectoryFormat::kTum) {
      const Association match = associate(reference.stamps, estimate.stamps, a.association);
      reference = select_poses(reference, match.reference_indices);
      estimate = select_poses(estimate, match.estimate_indices);
      in.associated = true;
    } else if (reference.size() != estimate.size()) {
      throw InputError("KITTI files carry no stamps and must hold one pose per frame each, but the reference has " +
                       std::to_string(reference.size()) + " poses and the estimate " + std::to_string(estimate.size()));
    }
    in.alignment = align_trajectory(estimate, reference, a.align, a.n_to_align);
  });
  in.reference = std::move(reference);
  in.estimate = in.alignment.aligned;
  return in;
}

nlohmann::json to_json(const Statistics& s) {
  return {{"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median}, {"std", s.std},
          {"min", s.min},   {"max", s.max},   {"sse", s.sse},       {"count", s.count}};
}

nlohmann::json describe_inputs(const EvalArgs& a, const Inputs& in) {
  nlohmann::json j{{"metric", a.metric},
                   {"reference", a.reference_path},
                   {"estimate", a.estimate_path},
                   {"format", a.format == TrajectoryFormat::kTum ? "tum" : "kitti"},
                   {"reference_poses", in.reference_poses},
                   {"estimate_poses", in.estimate_poses},
                   {"compared_poses", in.reference.size()}};
  if (!a.calibration_path.empty()) j["calibration"] = a.calibration_path;
  if (in.associated) j["association"] = {{"t_max_diff", a.association.max_diff}, {"t_offset", a.association.offset}};
  const Similarity& t = in.alignment.transform;
  nlohmann::json rotation = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rotation.push_back({t.rotation(r, 0), t.rotation(r, 1), t.rotation(r, 2)});
  j["alignment"] = {{"mode", to_string(a.align)},
                    {"rotation", rotation},
                    {"translation", {t.translation.x(), t.translation.y(), t.translation.z()}},
                    {"scale", t.scale}};
  if (a.n_to_align > 0) j["alignment"]["n_to_align"] = a.n_to_align;
  return j;
}

std::string unit_suffix(PoseRelation relation) {
  const std::string unit = unit_of(relation);
  return unit.empty() ? " (unitless)" : " [" + unit + "]";
}

void print_row(const std::string& name, const std::string& value) {
  std::cout << "  " << std::left << std::setw(11) << name << value << "\n";
}

std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

void print_header(const EvalArgs& a, const Inputs& in, const std::string& title) {
  std::cout << title << "\n";
  print_row("reference", a.reference_path + " (" + std::to_string(in.reference_poses) + " poses" +
                             (a.calibration_path.empty() ? "" : ", moved to the LiDAR frame by " + a.calibration_path) +
                             ")");
  print_row("estimate", a.estimate_path + " (" + std::to_string(in.estimate_poses) + " poses)");
  if (in.associated) {
    print_row("matched", std::to_string(in.reference.size()) + " poses within " + number(a.association.max_diff) +
                             " s (offset " + number(a.association.offset) + " s)");
  }
  std::string alignment = to_string(a.align);
  if (a.align == AlignmentMode::kSim3 || a.align == AlignmentMode::kScale) {
    alignment += ", scale " + number(in.alignment.transform.scale);
  }
  print_row("aligned", alignment);
}

void print_statistics(const std::vector<std::pair<std::string, Statistics>>& columns, const char* count_name) {
  std::cout << "  " << std::setw(11) << "";
  for (const auto& column : columns) std::cout << std::right << std::setw(20) << column.first;
  std::cout << "\n";
  const auto row = [&](const char* name, double Statistics::*member) {
    std::cout << "  " << std::left << std::setw(11) << name;
    for (const auto& column : columns) std::cout << std::right << std::setw(20) << number(column.second.*member);
    std::cout << "\n";
  };
  row("rmse", &Statistics::rmse);
  row("mean", &Statistics::mean);
  row("median", &Statistics::median);
  row("std", &Statistics::std);
  row("min", &Statistics::min);
  row("max", &Statistics::max);
  row("sse", &Statistics::sse);
  std::cout << "  " << std::left << std::setw(11) << count_name;
  for (const auto& column : columns) std::cout << std::right << std::setw(20) << column.second.count;
  std::cout << "\n";
}

int run_pose_error(const EvalArgs& a, const Inputs& in) {
  const bool relative = a.metric == "rpe";
  RpeOptions options = a.rpe;
  options.relation = a.relation;
  const MetricResult r = about_files(a, [&] {
    return relative ? relative_pose_error(in.reference, in.estimate, options)
                    : absolute_pose_error(in.reference, in.estimate, a.relation);
  });
  if (a.json) {
    nlohmann::json j = describe_inputs(a, in);
    j["relation"] = to_string(a.relation);
    j["unit"] = unit_of(a.relation);
    if (relative) {
      j["delta"] = options.pairs.delta;
      j["delta_unit"] = to_string(options.pairs.unit);
      j["all_pairs"] = options.pairs.all_pairs;
      j["pairs_from_reference"] = options.pairs_from_reference;
    }
    j["pairs"] = r.pairs.size();
    j["statistics"] = to_json(r.statistics);
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::string title = relative ? "RPE " : "APE ";
  title += to_string(a.relation) + unit_suffix(a.relation);
  if (relative) {
    title += ", delta " + number(options.pairs.delta) + " " + symbol_of(options.pairs.unit) +
             (options.pairs.all_pairs ? ", all pairs" : ", consecutive pairs") +
             (options.pairs_from_reference ? " of the reference" : " of the estimate");
  }
  print_header(a, in, title);
  print_statistics({{to_string(a.relation) + unit_suffix(a.relation), r.statistics}}, "pairs");
  return 0;
}

nlohmann::json to_json(const std::vector<KittiBin>& bins, const char* center_name) {
  nlohmann::json out = nlohmann::json::array();
  for (const KittiBin& b : bins) {
    out.push_back({{center_name, b.center},
                   {"translation_error_percent", double(b.translation_error) * 100.0},
                   {"rotation_error_deg_per_100m", double(b.rotation_error) * (180.0 / M_PI) * 100.0},
                   {"segments", b.segments}});
  }
  return out;
}

int run_kitti(const EvalArgs& a, const Inputs& in) {
  const KittiResult r = about_files(a, [&] { return kitti_odometry_error(in.reference, in.estimate); });
  const double t_percent = double(r.translation_error) * 100.0;
  const double r_deg_per_m = double(r.rotation_error) * (180.0 / M_PI);
  if (a.json) {
    nlohmann::json j = describe_inputs(a, in);
    j["translation_error_percent"] = t_percent;
    j["rotation_error_deg_per_m"] = r_deg_per_m;
    j["rotation_error_deg_per_100m"] = r_deg_per_m * 100.0;
    j["pairs"] = r.segments.size();
    j["translation_statistics"] = to_json(r.translation_statistics);
    j["rotation_statistics"] = to_json(r.rotation_statistics);
    j["by_length"] = to_json(r.by_length, "length_m");
    j["by_speed"] = to_json(r.by_speed, "speed_m_per_s");
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  print_header(a, in, "KITTI odometry drift over 100..800 m segments (devkit evaluate_odometry)");
  print_row("t_err", number(t_percent) + " %");
  print_row("r_err", number(r_deg_per_m) + " deg/m (" + number(r_deg_per_m * 100.0) + " deg/100 m)");
  print_statistics({{"t_err [%]", r.translation_statistics}, {"r_err [deg/100m]", r.rotation_statistics}}, "segments");
  return 0;
}

int run_eval(const CLI::App& sub, const EvalFlags& flags) {
  const EvalArgs a = resolve(flags);
  check_flags(sub, a);
  const Inputs in = load(a);
  return a.metric == "kitti" ? run_kitti(a, in) : run_pose_error(a, in);
}

template <typename T>
std::vector<std::string> names_of(const std::map<std::string, T>& choices) {
  std::vector<std::string> names;
  for (const auto& choice : choices) names.push_back(choice.first);
  return names;
}

// A number of seconds: finite, and with non_negative at least 0 (a stamp tolerance).
CLI::Validator seconds_validator(bool non_negative) {
  return CLI::Validator(
      [non_negative](std::string& v) {
        double x = 0;
        if (!CLI::detail::lexical_cast(v, x) || !std::isfinite(x)) return "must be a finite number of seconds, not " + v;
        if (non_negative && x < 0) return "must be 0 s or more, not " + v;
        return std::string();
      },
      "SECONDS");
}

template <typename T>
void add_choice(CLI::App& sub, const char* flag, std::string& value, const std::map<std::string, T>& choices,
                const char* help) {
  sub.add_option(flag, value, help)->check(CLI::IsMember(names_of(choices)))->capture_default_str();
}

}  // namespace

Command add_eval_command(CLI::App& app) {
  auto flags = std::make_shared<EvalFlags>();
  CLI::App* sub = app.add_subcommand("eval", "Compare an estimated trajectory with a reference (evo RPE/APE, KITTI drift)");
  sub->add_option("metric", flags->metric, "rpe (relative pose error), ape (absolute pose error) or kitti (devkit drift)")
      ->required()
      ->check(CLI::IsMember({"rpe", "ape", "kitti"}));
  sub->add_option("--ref", flags->reference_path, "Reference trajectory (ground truth)")->required();
  sub->add_option("--est", flags->estimate_path, "Estimated trajectory")->required();
  add_choice(*sub, "--format", flags->format, kFormats, "Trajectory file format of both files");
  sub->add_option("--delta", flags->delta, "RPE: distance between the poses of a pair")->capture_default_str();
  add_choice(*sub, "--delta-unit", flags->delta_unit, kDeltaUnits, "RPE: unit of --delta");
  sub->add_flag("--all-pairs", flags->all_pairs, "RPE: every pair at distance delta, not consecutive ones");
  sub->add_flag("--pairs-from-reference", flags->pairs_from_reference,
                "RPE: pick the pairs on the reference rather than the estimate");
  add_choice(*sub, "--align", flags->align, kAlignModes, "Align the estimate to the reference first");
  sub->add_option("--n-to-align", flags->n_to_align, "Fit the alignment on the first N poses only")
      ->check(count_validator());
  add_choice(*sub, "--relation", flags->relation, kRelations, "What the pose error measures");
  sub->add_option("--t-max-diff", flags->association.max_diff, "TUM: largest stamp difference of a match [s]")
      ->check(seconds_validator(true))
      ->capture_default_str();
  sub->add_option("--t-offset", flags->association.offset, "TUM: offset added to the estimate's stamps [s]")
      ->check(seconds_validator(false))
      ->capture_default_str();
  sub->add_option("--calib", flags->calibration_path,
                  "KITTI calibration Tr (velodyne to camera 0): move a camera-frame reference into the LiDAR frame");
  sub->add_flag("--json", flags->json, "Print one JSON object instead of a table");
  return [sub, flags] { return run_eval(*sub, *flags); };
}

}  // namespace canyon::cli
