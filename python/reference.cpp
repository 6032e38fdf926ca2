// ReferenceLine from Python: built from a scenario's route, a net's lanes or a polyline; conversions over
// (N, k) numpy arrays, read in place (C-contiguous float64) and written once.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/errors.h"
#include "plugin/geometry/frenet.h"
#include "plugin/geometry/path_matcher.h"
#include "plugin/geometry/reference_line.h"
#include "plugin/scenario/net_file.h"
#include "plugin/scenario/route_reference.h"
#include "plugin/scenario/scenario.h"
#include "python/bindings.h"

namespace py = pybind11;

namespace ft::py_bind {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

class PyReference {
 public:
  explicit PyReference(ReferenceLine line)
      : line_(std::make_shared<ReferenceLine>(std::move(line))), matcher_(std::make_shared<PathMatcher>(*line_)) {}

  static PyReference FromScenario(const std::string& path) {
    const Scenario s = Scenario::Load(path);  // a random route is drawn for the scenario's seed, as `run` does
    const NetFile net = NetFile::Load(s.net);
    return PyReference(
        BuildRouteReference(net, s.ego.route, s.ego.lane, s.ego.depart_pos, path + ": ego.route", s.ReferenceFor(s.ego))
            .line);
  }

  static PyReference FromLanes(const std::string& net_path, const std::vector<std::string>& lanes) {
    if (lanes.empty()) throw InputError("lanes: expected at least one lane id of " + net_path);
    const NetFile net = NetFile::Load(net_path);
    std::vector<Eigen::Vector2d> points;
    for (const std::string& id : lanes) {
      const size_t cut = id.rfind('_');
      const NetEdge* edge = cut == std::string::npos ? nullptr : net.FindEdge(id.substr(0, cut));
      const NetLane* lane = nullptr;
      if (edge) {
        for (const NetLane& l : edge->lanes) {
          if (l.id == id) lane = &l;
        }
      }
      if (!lane) throw InputError(net_path + ": lanes: no lane '" + id + "' in the net");
      for (const auto& [x, y] : lane->shape) points.emplace_back(x, y);
    }
    ReferenceLine::Options o;
    o.max_curvature = kReferenceMaxCurvature;  // corners between lanes are eased as for a route
    return PyReference(ReferenceLine::FromPolyline(points, o));
  }

  static PyReference FromPolyline(const Array& xy) {
    if (xy.ndim() != 2 || xy.shape(1) != 2) throw InputError("points: expected an (N, 2) array of x, y in m");
    const auto r = xy.unchecked<2>();
    std::vector<Eigen::Vector2d> points;
    for (py::ssize_t i = 0; i < r.shape(0); ++i) points.emplace_back(r(i, 0), r(i, 1));
    return PyReference(ReferenceLine::FromPolyline(points));
  }

  /// Columns s, l, dtheta (NaN without headings), kappa_r; rows matched in order, warm-started (as
  /// `frenettrack frenet`).
  py::array_t<double> ToFrenet(const Array& xy, const std::optional<Array>& heading) const {
    if (xy.ndim() != 2 || xy.shape(1) != 2) throw InputError("xy: expected an (N, 2) array of x, y in m");
    const py::ssize_t n = xy.shape(0);
    if (heading && (heading->ndim() != 1 || heading->shape(0) != n)) {
      throw InputError("heading: expected an (N,) array of rad matching xy's " + std::to_string(n) + " rows");
    }
    py::array_t<double> out({n, py::ssize_t{4}});
    const double* p = xy.data();
    const double* h = heading ? heading->data() : nullptr;
    double* o = out.mutable_data();
    py::ssize_t bad = -1;
    {
      py::gil_scoped_release release;
      double hint = NAN;
      for (py::ssize_t i = 0; i < n; ++i) {
        const double x = p[2 * i], y = p[2 * i + 1];
        const double th = h ? h[i] : NAN;
        if (!std::isfinite(x) || !std::isfinite(y) || (h && !std::isfinite(th))) {
          bad = i;
          break;
        }
        const MatchResult m = matcher_->Match({x, y}, th, hint);
        hint = m.ref.s;
        CartesianState c;
        c.x = x;
        c.y = y;
        c.theta = h ? th : m.ref.theta;
        const FrenetState f = ft::ToFrenet(m.ref, c);
        o[4 * i] = f.s;
        o[4 * i + 1] = m.l;
        o[4 * i + 2] = h ? f.dtheta : NAN;
        o[4 * i + 3] = m.ref.kappa;
      }
    }
    if (bad >= 0) {
      throw InputError((h ? "xy, heading: row " : "xy: row ") + std::to_string(bad) + ": expected finite values");
    }
    return out;
  }

  /// (N, 2) s, l or (N, 3) s, l, l_prime -> (N, 3) x, y, heading.
  py::array_t<double> ToCartesian(const Array& sl) const {
    if (sl.ndim() != 2 || (sl.shape(1) != 2 && sl.shape(1) != 3)) {
      throw InputError("sl: expected an (N, 2) array of s, l or (N, 3) of s, l, l_prime in m");
    }
    const py::ssize_t n = sl.shape(0), k = sl.shape(1);
    py::array_t<double> out({n, py::ssize_t{3}});
    const double* p = sl.data();
    double* o = out.mutable_data();
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) {
      FrenetState f;
      f.s = p[k * i];
      f.l = p[k * i + 1];
      f.l_prime = k == 3 ? p[k * i + 2] : 0.0;
      const CartesianState c = ft::ToCartesian(line_->At(f.s), f);
      o[3 * i] = c.x;
      o[3 * i + 1] = c.y;
      o[3 * i + 2] = c.theta;
    }
    return out;
  }

  double Heading(double s) const { return line_->At(s).theta; }
  double Curvature(double s) const { return line_->At(s).kappa; }
  const ReferenceLine& line() const { return *line_; }

 private:
  std::shared_ptr<ReferenceLine> line_;
  std::shared_ptr<PathMatcher> matcher_;  // refers to *line_
};

}  // namespace

void BindReference(py::module_& m) {
  py::class_<PyReference>(m, "ReferenceLine",
                          "A smooth arc-length reference (quintic spans, ~1e-7 relative in s) with Frenet conversion")
      .def_static("from_scenario", &PyReference::FromScenario, py::arg("path"),
                  "The reference of a scenario's ego route (the route drawn for its seed when random)")
      .def_static("from_lanes", &PyReference::FromLanes, py::arg("net"), py::arg("lanes"),
                  "The centre lines of these lanes of a .net.xml, in order, smoothed")
      .def_static("from_polyline", &PyReference::FromPolyline, py::arg("points"),
                  "A reference through an (N, 2) polyline of x, y (closed when the ends coincide)")
      .def_property_readonly("length", [](const PyReference& r) { return r.line().length(); })
      .def_property_readonly("closed", [](const PyReference& r) { return r.line().closed(); })
      .def("to_frenet", &PyReference::ToFrenet, py::arg("xy"), py::arg("heading") = py::none(),
           "(N, 2) x, y [and (N,) heading, rad] -> (N, 4) s, l, dtheta (NaN without heading), kappa_r")
      .def("to_cartesian", &PyReference::ToCartesian, py::arg("sl"),
           "(N, 2) s, l or (N, 3) s, l, l_prime -> (N, 3) x, y, heading")
      .def("heading", py::vectorize(&PyReference::Heading), py::arg("s"), "Heading of the line at s, rad")
      .def("curvature", py::vectorize(&PyReference::Curvature), py::arg("s"), "Curvature at s, 1/m (> 0 turning left)");
}

}  // namespace ft::py_bind
