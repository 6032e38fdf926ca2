#include "plugin/sumo/geo.h"

#include <proj.h>

#include "common/errors.h"
#include "plugin/sumo/sumo_build.h"

namespace ft {

Geo::Geo(const std::string& proj_parameter, double offset_x, double offset_y, const std::string& where)
    : proj_(proj_parameter), ox_(offset_x), oy_(offset_y) {
  if (proj_parameter.empty() || proj_parameter == "!") return;
  ctx_ = proj_context_create();
  proj_log_level(ctx_, PJ_LOG_NONE);
  if (*sumo_build::kProjData != '\0') {
    // The PROJ that SUMO's wheel bundles reads its own release's database, not the system's.
    const char* paths[] = {sumo_build::kProjData};
    proj_context_set_search_paths(ctx_, 1, paths);
  }
  std::string crs = proj_parameter;
  if (crs.find("+type=crs") == std::string::npos) crs += " +type=crs";
  PJ* raw = proj_create_crs_to_crs(ctx_, "EPSG:4326", crs.c_str(), nullptr);
  if (raw == nullptr) {
#ifdef FT_PROJ_BEFORE_8
    const std::string err = proj_errno_string(proj_context_errno(ctx_));
#else
    const std::string err = proj_context_errno_string(ctx_, proj_context_errno(ctx_));
#endif
    proj_context_destroy(ctx_);
    ctx_ = nullptr;
    throw InputError(where + ": projParameter '" + proj_parameter + "' is not a projection PROJ knows (" + err + ")");
  }
  // Longitude first, whatever the CRS's axis order.
  pj_ = proj_normalize_for_visualization(ctx_, raw);
  proj_destroy(raw);
  if (pj_ == nullptr) {
    proj_context_destroy(ctx_);
    ctx_ = nullptr;
    throw InputError(where + ": projParameter '" + proj_parameter + "' cannot be normalised by PROJ");
  }
}

Geo::~Geo() {
  if (pj_ != nullptr) proj_destroy(pj_);
  if (ctx_ != nullptr) proj_context_destroy(ctx_);
}

LonLat Geo::ToLonLat(double x, double y) const {
  const PJ_COORD in = proj_coord(x - ox_, y - oy_, 0, 0);
  const PJ_COORD out = proj_trans(pj_, PJ_INV, in);
  return {out.xy.x, out.xy.y};
}

void Geo::FromLonLat(const LonLat& ll, double* x, double* y) const {
  const PJ_COORD out = proj_trans(pj_, PJ_FWD, proj_coord(ll.lon, ll.lat, 0, 0));
  *x = out.xy.x + ox_;
  *y = out.xy.y + oy_;
}

}  // namespace ft
