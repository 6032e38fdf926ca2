// frenettrack._core: FrenetTrack's C++ core for Python. Errors keep the CLI's one-line messages:
// bad input raises ValueError, a SUMO or I/O failure RuntimeError.

#include <pybind11/pybind11.h>

#include "common/errors.h"
#include "common/version.h"
#include "plugin/sumo/sumo_process.h"
#include "python/bindings.h"

namespace py = pybind11;

long long ft::py_bind::g_cpp_work_ns = 0;

PYBIND11_MODULE(_core, m) {
  m.doc() = "FrenetTrack's C++ core (co-simulation with SUMO, Frenet references, controllers)";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ft::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const ft::RuntimeFailure& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  m.attr("__version__") = ft::kVersion;
  m.attr("sumo_version") = ft::kSumoVersion;
  m.attr("sumo_home") = ft::SumoHome();
  m.def("cpp_work_ns", [] { return ft::py_bind::g_cpp_work_ns; },
        "ns spent in C++ work so far (steps, resets, act), for measuring the Python overhead");
  ft::py_bind::BindTypes(m);
  ft::py_bind::BindReference(m);
  ft::py_bind::BindControllers(m);
  ft::py_bind::BindEnv(m);
  ft::py_bind::BindFleetEnv(m);
}
