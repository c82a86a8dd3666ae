// The Python module `roadtest` (docs/python.md): the vessel SDK's callback
// API (roadtest.Vessel) and the evaluation of recorded tracks
// (roadtest.evaluate), both on the C++ code the roadtest command runs.
#include <pybind11/pybind11.h>

#include "vessel_sdk/python/bindings.h"

PYBIND11_MODULE(roadtest, m) {
  m.doc() =
      "roadtest: take the COLREGS road test with a Python vessel (Vessel) and score recorded "
      "tracks (evaluate). Frames and units as the C++ SDK: x_m east, y_m north of the scenario's "
      "origin (m), compass degrees, m/s, s. See docs/python.md.";
#ifdef ROADTEST_VERSION
  m.attr("__version__") = ROADTEST_VERSION;
#endif
  roadtest::python::BindEvaluate(m);
  roadtest::python::BindVessel(m);
}
