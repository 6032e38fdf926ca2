#include "plugin/scenario/sumo_net.h"

#include <unistd.h>

#include <pugixml.hpp>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "common/errors.h"
#include "common/temp_files.h"

namespace ft {
namespace {

// Distance from p to the segment a-b.
double SegmentDistance(const std::pair<double, double>& p, const std::pair<double, double>& a,
                       const std::pair<double, double>& b) {
  const double dx = b.first - a.first, dy = b.second - a.second;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.first - a.first) * dx + (p.second - a.second) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(a.first + t * dx - p.first, a.second + t * dy - p.second);
}

}  // namespace

std::string ThinShape(const std::string& shape, double tolerance, size_t* kept_count, size_t* total) {
  std::vector<std::string> tokens;
  std::vector<std::pair<double, double>> points;
  std::istringstream in(shape);
  std::string token;
  while (in >> token) {
    const auto comma = token.find(',');
    const char* text = token.c_str();
    char* end_x = nullptr;
    char* end_y = nullptr;
    const double x = std::strtod(text, &end_x);
    const double y = comma == std::string::npos ? NAN : std::strtod(text + comma + 1, &end_y);
    const bool parsed = comma != std::string::npos && end_x == text + comma && end_y != text + comma + 1 &&
                        (*end_y == '\0' || *end_y == ',');
    if (!parsed || !std::isfinite(x) || !std::isfinite(y)) {  // not ours to judge: SUMO reports it; leave the shape alone
      if (kept_count != nullptr) *kept_count = 0;
      if (total != nullptr) *total = 0;
      return shape;
    }
    tokens.push_back(token);
    points.emplace_back(x, y);
  }
  const size_t n = points.size();
  if (total != nullptr) *total = n;
  std::vector<char> keep(n, n < 3 || tolerance <= 0 ? 1 : 0);
  if (n >= 3 && tolerance > 0) {
    keep.front() = keep.back() = 1;
    std::vector<std::pair<size_t, size_t>> stack{{0, n - 1}};
    while (!stack.empty()) {
      const auto [a, b] = stack.back();
      stack.pop_back();
      double worst = -1.0;
      size_t at = a;
      for (size_t i = a + 1; i < b; ++i) {
        const double d = SegmentDistance(points[i], points[a], points[b]);
        if (d > worst) worst = d, at = i;
      }
      if (worst > tolerance) {
        keep[at] = 1;
        stack.emplace_back(a, at);
        stack.emplace_back(at, b);
      }
    }
  }
  std::string out;
  size_t count = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    if (count++ > 0) out += ' ';
    out += tokens[i];
  }
  if (kept_count != nullptr) *kept_count = count;
  return out;
}

SumoNet::~SumoNet() {
  if (!copy_.empty()) RemoveTempFile(copy_);
}

const std::filesystem::path& SumoNet::For(const std::filesystem::path& net, double tolerance) {
  if (net == source_ && tolerance == tolerance_) return result_;
  source_ = net;
  tolerance_ = tolerance;
  result_ = net;
  before_ = after_ = 0;
  if (tolerance <= 0) return result_;
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(net.c_str(), pugi::parse_default);
  if (!parsed) throw InputError(net.string() + ": not a readable XML file (" + parsed.description() + ")");
  for (pugi::xml_node edge : doc.child("net").children("edge")) {
    for (pugi::xml_node lane : edge.children("lane")) {
      pugi::xml_attribute shape = lane.attribute("shape");
      if (!shape) continue;
      const std::string text = shape.value();
      size_t kept = 0, total = 0;
      const std::string thin = ThinShape(text, tolerance, &kept, &total);
      if (kept == 0) continue;
      before_ += total;
      after_ += kept;
      if (thin != text) shape.set_value(thin.c_str());
    }
  }
  if (after_ == before_) return result_;
  if (copy_.empty()) {
    copy_ = NewTempPath("net", ".net.xml");
    RegisterTempFile(copy_);
  }
  const std::filesystem::path part = copy_.string() + ".part";
  if (!doc.save_file(part.c_str(), "  ", pugi::format_raw)) {
    throw RuntimeFailure("cannot write SUMO's copy of " + net.string() + " to " + part.string());
  }
  std::error_code ec;
  std::filesystem::rename(part, copy_, ec);
  if (ec) throw RuntimeFailure("cannot write SUMO's copy of " + net.string() + " to " + copy_.string() + ": " + ec.message());
  result_ = copy_;
  return result_;
}

}  // namespace ft
