#pragma once
// The copy of a scenario's net that SUMO loads: every lane shape thinned to a tolerance (Douglas-Peucker),
// everything else as written. SUMO's work per step on a remote-controlled ego (moveToXY's route matching
// and lateral offset) and on its own cars grows with the points of their lanes; surveyed and GPS-derived
// nets carry a point every metre where a few per curve describe the road to within centimetres.
// Lane lengths stay as written, so lane positions keep their units; FrenetTrack's own reference is still
// built from the original net.

#include <filesystem>
#include <string>

namespace ft {

/// A lane shape ("x,y[,z] x,y[,z] ...") with the points Douglas-Peucker drops at `tolerance` m removed; the
/// kept points keep their text. Every dropped point is within `tolerance` of the thinned line (2D; z is
/// carried by the kept points). `kept` and `total` (if given) receive the points kept and given; a shape
/// that does not parse comes back as it is, with both 0 (SUMO will say what is wrong with it).
std::string ThinShape(const std::string& shape, double tolerance, size_t* kept = nullptr, size_t* total = nullptr);

/// Writes the thinned copy of a net to a temporary file, removed with this object.
class SumoNet {
 public:
  SumoNet() = default;
  SumoNet(const SumoNet&) = delete;
  SumoNet& operator=(const SumoNet&) = delete;
  ~SumoNet();

  /// The file SUMO should load for `net` at `tolerance` m: `net` itself when tolerance is 0 or no lane
  /// loses a point, otherwise the thinned copy (written once per net and tolerance).
  /// @throws InputError naming `net` when it cannot be read; RuntimeFailure when the copy cannot be written.
  const std::filesystem::path& For(const std::filesystem::path& net, double tolerance);

  size_t points_before() const { return before_; }
  size_t points_after() const { return after_; }

 private:
  std::filesystem::path source_, copy_, result_;
  double tolerance_ = -1.0;
  size_t before_ = 0, after_ = 0;
};

}  // namespace ft
