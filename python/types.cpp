// TrackingState (what controllers read) and Command (what they return), as read-only Python values.

#include <pybind11/pybind11.h>
#include <pybind11/numpy.h>

#include <cstdio>

#include "policy/control/tracking_state.h"
#include "python/bindings.h"

namespace py = pybind11;

namespace ft::py_bind {

void BindTypes(py::module_& m) {
  py::class_<TrackingState>(m, "TrackingState",
                            "The ego's tracking state (SI units, rear axle; see policy/control/tracking_state.h)")
      .def_readonly("t", &TrackingState::t)
      .def_readonly("dt", &TrackingState::dt)
      .def_readonly("x", &TrackingState::x)
      .def_readonly("y", &TrackingState::y)
      .def_readonly("theta", &TrackingState::theta)
      .def_readonly("v", &TrackingState::v)
      .def_readonly("a", &TrackingState::a)
      .def_readonly("yaw_rate", &TrackingState::yaw_rate)
      .def_readonly("v_lat", &TrackingState::v_lat)
      .def_readonly("steer", &TrackingState::steer)
      .def_readonly("prev_steer_cmd", &TrackingState::prev_steer_cmd)
      .def_readonly("prev_accel_cmd", &TrackingState::prev_accel_cmd)
      .def_readonly("prev_steer", &TrackingState::prev_steer)
      .def_property_readonly("older_steer_cmds",
                             [](const TrackingState& s) {
                               return py::make_tuple(s.older_steer_cmds[0], s.older_steer_cmds[1], s.older_steer_cmds[2]);
                             })
      .def_readonly("s", &TrackingState::s)
      .def_readonly("l", &TrackingState::l)
      .def_readonly("l_dot", &TrackingState::l_dot)
      .def_readonly("dtheta", &TrackingState::dtheta)
      .def_readonly("s_dot", &TrackingState::s_dot)
      .def_readonly("kappa_r", &TrackingState::kappa_r)
      .def_readonly("dkappa_r", &TrackingState::dkappa_r)
      .def_readonly("front_l", &TrackingState::front_l)
      .def_readonly("front_dtheta", &TrackingState::front_dtheta)
      .def_readonly("v_target", &TrackingState::v_target)
      .def_readonly("v_ref", &TrackingState::v_ref)
      .def_readonly("leader_gap", &TrackingState::leader_gap)
      .def_readonly("leader_speed", &TrackingState::leader_speed)
      .def_readonly("remaining", &TrackingState::remaining)
      .def_property_readonly(
          "preview",
          [](const TrackingState& s) {
            // (21, 6): ds, x, y, heading, kappa, v_ref per preview point, vehicle frame.
            py::array_t<double> a({kPreviewPoints, 6});
            auto w = a.mutable_unchecked<2>();
            for (int i = 0; i < kPreviewPoints; ++i) {
              const PreviewPoint& p = s.preview[static_cast<size_t>(i)];
              const double row[6] = {p.ds, p.x, p.y, p.heading, p.kappa, p.v_ref};
              for (int j = 0; j < 6; ++j) w(i, j) = row[j];
            }
            return a;
          },
          "(21, 6) array: ds, x, y, heading, kappa, v_ref of each preview point (vehicle frame)")
      .def("__repr__", [](const TrackingState& s) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "TrackingState(t=%.2f, s=%.3f, l=%.4f, dtheta=%.4f, v=%.3f)", s.t, s.s, s.l,
                      s.dtheta, s.v);
        return std::string(buf);
      });

  py::class_<ControlAction>(m, "Command", "A full command: road-wheel steering angle (rad) and acceleration (m/s^2)")
      .def(py::init([](double steer, double accel) { return ControlAction{steer, accel}; }), py::arg("steer") = 0.0,
           py::arg("accel") = 0.0)
      .def_readonly("steer", &ControlAction::steer)
      .def_readonly("accel", &ControlAction::accel)
      .def(py::pickle([](const ControlAction& c) { return py::make_tuple(c.steer, c.accel); },
                      [](const py::tuple& t) { return ControlAction{t[0].cast<double>(), t[1].cast<double>()}; }))
      .def("__repr__", [](const ControlAction& c) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "Command(steer=%.6f, accel=%.6f)", c.steer, c.accel);
        return std::string(buf);
      });
}

}  // namespace ft::py_bind
