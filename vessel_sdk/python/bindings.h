// The parts of the Python module `roadtest` (docs/python.md), each adding
// its classes and functions to the module object:
//   BindVessel    roadtest.Vessel and the SDK's plain data (vessel.cc);
//   BindEvaluate  roadtest.evaluate and roadtest.Error (evaluate.cc).
// Internal to the module: nothing here is installed.
#pragma once

#include <pybind11/pybind11.h>

namespace roadtest::python {

void BindVessel(pybind11::module_& m);
void BindEvaluate(pybind11::module_& m);

}  // namespace roadtest::python
