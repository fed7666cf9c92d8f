// read_scan, open_sequence and what they return. Scans and stamps come out as views of memory the returned
// object owns: nothing is copied out of canyon.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>
#include <optional>

#include "core/io/sequence.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"

namespace canyon::python {
namespace {

using namespace pybind11::literals;

static_assert(sizeof(Vec3f) == 3 * sizeof(float), "points are viewed as (N, 3) float32");

// The CLI's warning (read_scan_warn), as a Python warning.
void warn_dropped(const std::string& name, const ScanReadReport& r) {
  const std::size_t dropped = r.dropped_nonfinite + r.dropped_zero;
  if (dropped == 0) return;
  const std::string message = "canyon: " + name + ": dropped " + std::to_string(dropped) + " of " +
                              std::to_string(r.points_in_file) + " points (" + std::to_string(r.dropped_nonfinite) +
                              " NaN/Inf, " + std::to_string(r.dropped_zero) + " at (0,0,0))";
  if (PyErr_WarnEx(PyExc_RuntimeWarning, message.c_str(), 1) != 0) throw py::error_already_set();
}

// Python's indexing: negative counts from the end.
std::size_t frame_index(const Sequence& sequence, py::ssize_t i) {
  const auto n = py::ssize_t(sequence.size());
  if (i < -n || i >= n) throw py::index_error("frame " + std::to_string(i) + " of a " + std::to_string(n) + "-frame sequence");
  return std::size_t(i < 0 ? i + n : i);
}

std::unique_ptr<Scan> read_frame(const Sequence& sequence, py::ssize_t i) {
  const std::size_t frame = frame_index(sequence, i);
  auto scan = std::make_unique<Scan>();
  {
    py::gil_scoped_release release;
    scan->cloud = sequence.read(frame, &scan->report);
  }
  warn_dropped(sequence.frame_name(frame), scan->report);
  return scan;
}

std::string describe(const Scan& s) {
  std::string text = "Scan(" + std::to_string(s.cloud.size()) + " points";
  if (s.cloud.has_intensity()) text += ", intensity";
  if (s.cloud.has_ring()) text += ", ring";
  if (s.cloud.has_time()) text += ", time";
  return text + ")";
}

}  // namespace

void bind_io(py::module_& m) {
  py::class_<Scan>(m, "Scan", "One scan. Its arrays are views of the scan's memory; attributes it lacks are None.")
      .def("__len__", [](const Scan& s) { return s.cloud.size(); })
      .def("__repr__", &describe)
      .def_property_readonly("points", [](py::object self) {
        const PointCloud& c = self.cast<const Scan&>().cloud;
        return view(reinterpret_cast<const float*>(c.points.data()), c.size(), 3, self);
      }, "(N, 3) float32")
      .def_property_readonly("intensity", [](py::object self) { return attribute(self.cast<const Scan&>().cloud.intensity, self); })
      .def_property_readonly("ring", [](py::object self) { return attribute(self.cast<const Scan&>().cloud.ring, self); })
      .def_property_readonly("time", [](py::object self) { return attribute(self.cast<const Scan&>().cloud.time, self); },
                             "(N,) float32, seconds from the scan's stamp")
      .def_property_readonly("label", [](py::object self) { return attribute(self.cast<const Scan&>().cloud.label, self); })
      .def_property_readonly("moving", [](py::object self) { return attribute(self.cast<const Scan&>().cloud.moving, self); })
      .def_property_readonly("points_in_file", [](const Scan& s) { return s.report.points_in_file; })
      .def_property_readonly("dropped_nonfinite", [](const Scan& s) { return s.report.dropped_nonfinite; })
      .def_property_readonly("dropped_zero", [](const Scan& s) { return s.report.dropped_zero; });

  m.def("read_scan", [](const std::filesystem::path& path) {
    auto scan = std::make_unique<Scan>();
    {
      py::gil_scoped_release release;
      scan->cloud = read_scan(path, &scan->report);
    }
    warn_dropped(path.string(), scan->report);
    return scan;
  }, "path"_a, "A .pcd, .ply or KITTI .bin scan; NaN/Inf and (0,0,0) points are dropped with a warning, as the CLI does.");

  py::class_<Sequence>(m, "Sequence", "A directory of scans or a recording (bag, MCAP, rosbag2, pcap).")
      .def("__len__", &Sequence::size)
      .def("read", &read_frame, "i"_a, "Scan i (negative counts from the end).")
      .def("frame_name", [](const Sequence& s, py::ssize_t i) { return s.frame_name(frame_index(s, i)); }, "i"_a)
      .def_property_readonly("stamps", [](py::object self) {
        const auto& s = self.cast<const Sequence&>().stamps;
        return view(s.data(), s.size(), 0, self);
      }, "(N,) float64 seconds")
      .def_readonly("root", &Sequence::root)
      .def_readonly("stamp_source", &Sequence::stamp_source)
      .def_property_readonly("ground_truth", [](const Sequence& s) -> py::object {
        if (!s.ground_truth) return py::none();
        return to_array(*s.ground_truth);
      }, "(N, 4, 4) float64 T_world_scan, or None")
      .def_property_readonly("warnings", [](const Sequence& s) {
        return s.recording ? s.recording->warnings() : std::vector<std::string>{};
      });

  m.def("open_sequence", [](const std::filesystem::path& path, std::optional<std::string> topic, double period,
                            bool record_stamps, std::optional<std::string> velodyne_model, double cut_azimuth_deg) {
    RecordingOptions options;
    options.topic = topic.value_or("");
    options.record_stamps = record_stamps;
    options.velodyne_model = velodyne_model.value_or("");
    options.cut_azimuth_deg = cut_azimuth_deg;
    py::gil_scoped_release release;
    return std::make_unique<Sequence>(open_sequence(path, period, options));
  }, "path"_a, "topic"_a = py::none(), "period"_a = 0.1, "record_stamps"_a = false, "velodyne_model"_a = py::none(),
     "cut_azimuth_deg"_a = 0.0,
     "As `canyon odometry` opens its input: a scan directory, or a recording read frame by frame.");
}

}  // namespace canyon::python
