#pragma once
// The pieces of the `frenettrack._core` extension module; the Python package (frenettrack/) wraps them.

#include <pybind11/pybind11.h>

namespace ft {
class Controller;
}

namespace ft::py_bind {

void BindTypes(pybind11::module_& m);        // TrackingState, Command
void BindReference(pybind11::module_& m);    // ReferenceLine
void BindControllers(pybind11::module_& m);  // Controller, make_controller
void BindEnv(pybind11::module_& m);          // CoreEnv

/// The C++ controller inside a Python Controller object.
Controller& ControllerOf(pybind11::handle controller);

}  // namespace ft::py_bind
