#pragma once
// The module's parts, one file each: scans and sequences, registration and odometry, evaluation, the simulator.
#include <pybind11/pybind11.h>

namespace canyon::python {

void bind_io(pybind11::module_& m);
void bind_registration(pybind11::module_& m);
void bind_eval(pybind11::module_& m);
void bind_sim(pybind11::module_& m);

}  // namespace canyon::python
