#pragma once
// The pieces of the `frenettrack._core` extension module; the Python package (frenettrack/) wraps them.

#include <pybind11/pybind11.h>

#include <chrono>

namespace ft {
class Controller;
}

namespace ft::py_bind {

void BindTypes(pybind11::module_& m);        // TrackingState, Command
void BindReference(pybind11::module_& m);    // ReferenceLine
void BindControllers(pybind11::module_& m);  // Controller, make_controller
void BindEnv(pybind11::module_& m);          // CoreEnv
void BindFleetEnv(pybind11::module_& m);     // CoreFleetEnv

/// Wall time spent in C++ work (Env steps and resets, controllers' act), ns: a benchmark subtracts it from
/// its Python loop's time to get the cost of crossing into Python.
extern long long g_cpp_work_ns;
struct WorkTimer {
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  ~WorkTimer() {
    g_cpp_work_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
  }
};

/// The C++ controller inside a Python Controller object.
Controller& ControllerOf(pybind11::handle controller);

}  // namespace ft::py_bind
