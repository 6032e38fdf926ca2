#include "plugin/scenario/reference_stats.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ft {

ReferenceStats MeasureReference(const RouteReference& ref, const ReferenceShape& shape, double step) {
  ReferenceStats st;
  const ReferenceLine& line = ref.line;
  st.length = line.length();
  const std::vector<Eigen::Vector2d>& poly = ref.polyline;
  std::vector<double> chord(poly.size(), 0.0);
  for (size_t i = 1; i < poly.size(); ++i) chord[i] = chord[i - 1] + (poly[i] - poly[i - 1]).norm();
  const double scale = st.length > 0 && !chord.empty() ? chord.back() / st.length : 1.0;
  constexpr double kWindow = 40.0;  // m of chord either side of the sample's own place
  std::vector<double> dkappa;
  size_t lo = 0;
  for (double s = 0.0; s <= st.length; s += step) {
    const ReferencePoint p = line.At(s);
    st.kappa_max = std::max(st.kappa_max, std::abs(p.kappa));
    dkappa.push_back(std::abs(p.dkappa));
    const Eigen::Vector2d at(p.x, p.y);
    const double u = s * scale;
    while (lo + 1 < chord.size() && chord[lo + 1] < u - kWindow) ++lo;
    double best = INFINITY;
    for (size_t i = lo; i + 1 < poly.size() && chord[i] <= u + kWindow; ++i) {
      const Eigen::Vector2d seg = poly[i + 1] - poly[i];
      const double w = std::clamp((at - poly[i]).dot(seg) / std::max(seg.squaredNorm(), 1e-12), 0.0, 1.0);
      best = std::min(best, (at - poly[i] - w * seg).norm());
    }
    if (!std::isfinite(best)) continue;
    st.lane_deviation_max = std::max(st.lane_deviation_max, best);
    st.corridor_excess_max = std::max(st.corridor_excess_max, best - shape.Corridor(ref.SpanAt(s).width));
  }
  if (!dkappa.empty()) {
    std::vector<double> sorted = dkappa;
    const size_t k = std::min(sorted.size() - 1, static_cast<size_t>(std::floor(0.99 * static_cast<double>(sorted.size() - 1))));
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(k), sorted.end());
    st.dkappa_p99 = sorted[k];
    st.dkappa_max = *std::max_element(dkappa.begin(), dkappa.end());
  }
  for (const ReferenceRepair& r : ref.repairs) st.eased_corners += r.kind == "corner eased" ? 1 : 0;
  return st;
}

}  // namespace ft
