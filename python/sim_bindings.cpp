// canyon.simulate: run_simulation, the code `canyon simulate` runs, with the same options and defaults.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "python/bindings.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::python {

namespace py = pybind11;
using namespace pybind11::literals;

void bind_sim(py::module_& m) {
  m.def("simulate", [](const std::filesystem::path& out, const std::string& preset, std::size_t frames, uint64_t seed,
                       const std::string& sensor, std::optional<std::filesystem::path> trajectory,
                       std::optional<std::filesystem::path> calibration, bool distortion, std::size_t stride,
                       bool handheld) {
    // The CLI's bounds: more than a million sweeps is a typing error, not a drive.
    if (frames < 1 || frames > 1000000) throw py::value_error("frames: 1 to 1000000, got " + std::to_string(frames));
    if (stride < 1 || stride > 1000) throw py::value_error("stride: 1 to 1000, got " + std::to_string(stride));
    sim::SimulationOptions options;
    options.preset = sim::preset_by_name(preset);
    options.frames = frames;
    options.seed = seed;
    options.sensor = sensor;
    options.trajectory = trajectory;
    options.calibration = calibration;
    options.distortion = distortion;
    options.stride = stride;
    options.handheld = handheld;
    options.output = out;
    {
      py::gil_scoped_release release;
      sim::run_simulation(options);
    }
    return out;
  }, "out"_a, "preset"_a = "canyon", "frames"_a = 100, "seed"_a = 1, "sensor"_a = "hdl32e", "trajectory"_a = py::none(),
     "calibration"_a = py::none(), "distortion"_a = true, "stride"_a = 1, "handheld"_a = false,
     "Writes a simulated drive to the directory `out`, as `canyon simulate` does (scans/, times.txt, ground truth, "
     "factors.csv), and returns its path. preset: open, canyon, corridor or viaduct; sensor: hdl32e, vlp16 or hdl64e.");
}

}  // namespace canyon::python
