#pragma once
// Geo-reference of a SUMO net: lon/lat <-> network coordinates with PROJ, from the net's
// <location projParameter netOffset>: (x, y) = proj(lon, lat) + netOffset. Nets without a projection
// (projParameter "!") have none: Geo::valid() is false.

#include <memory>
#include <string>

// PROJ's handles, declared here so the header needs no PROJ include.
struct pj_ctx;
struct PJconsts;

namespace ft {

struct LonLat {
  double lon = 0.0, lat = 0.0;  ///< degrees (WGS84)
};

class Geo {
 public:
  /// @throws InputError when PROJ rejects `proj_parameter` (naming `where`).
  Geo(const std::string& proj_parameter, double offset_x, double offset_y, const std::string& where);
  ~Geo();
  Geo(const Geo&) = delete;
  Geo& operator=(const Geo&) = delete;

  bool valid() const { return pj_ != nullptr; }
  const std::string& proj_parameter() const { return proj_; }
  /// Network (x, y) m -> lon/lat. @pre valid()
  LonLat ToLonLat(double x, double y) const;
  /// lon/lat -> network (x, y) m. @pre valid()
  void FromLonLat(const LonLat& ll, double* x, double* y) const;

 private:
  std::string proj_;
  double ox_ = 0.0, oy_ = 0.0;
  ::pj_ctx* ctx_ = nullptr;
  ::PJconsts* pj_ = nullptr;
};

}  // namespace ft
