// import canyon: the library from Python, numpy in and numpy out (see README.md, "Using the library").
#include <pybind11/stl.h>

#include "core/registration/methods.hpp"
#include "core/types/error.hpp"
#include "core/version.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(canyon, m) {
  m.doc() = "canyon: LiDAR registration and odometry (read_scan, open_sequence, register, Odometry, simulate, eval)";
  // canyon's errors keep their message; InputError is a ValueError, so `except ValueError` catches bad input.
  py::register_local_exception<canyon::InputError>(m, "InputError", PyExc_ValueError);
  py::register_local_exception<canyon::BackendError>(m, "BackendError", PyExc_RuntimeError);
  m.attr("__version__") = canyon::version();
  m.def("methods", &canyon::method_names, "The registered methods' names, as `canyon methods` lists them.");
  canyon::python::bind_io(m);
  canyon::python::bind_registration(m);
  canyon::python::bind_sim(m);
  py::module_ eval = m.def_submodule("eval");
  canyon::python::bind_eval(eval);
}
