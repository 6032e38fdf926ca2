// GPS tracks as references: lon/lat through PROJ, matched to the lanes they follow.
#include "plugin/scenario/gps_track.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "common/errors.h"
#include "plugin/scenario/scenario.h"
#include "tests/common/test_util.h"

namespace ft::test {
namespace {

const std::filesystem::path kGeoNet = SourceDir() / "networks/geo_road/geo_road.net.xml";

// Lon/lat of points along the given lanes, every ~12 m, pushed sideways by `offset` m.
std::vector<LonLat> TrackAlong(const std::vector<std::string>& lanes, double offset) {
  const NetFile net = NetFile::Load(kGeoNet);
  const Geo geo(net.location().proj_parameter, net.location().offset_x, net.location().offset_y, "test");
  std::vector<LonLat> out;
  for (const std::string& id : lanes) {
    const NetEdge* e = net.FindEdge(id.substr(0, id.rfind('_')));
    const auto& shape = e->lanes[static_cast<size_t>(std::stoi(id.substr(id.rfind('_') + 1)))].shape;
    for (size_t k = 0; k + 1 < shape.size(); ++k) {
      const double dx = shape[k + 1].first - shape[k].first, dy = shape[k + 1].second - shape[k].second;
      const double len = std::hypot(dx, dy);
      for (double d = 0; d < len; d += 12.0) {
        const double x = shape[k].first + dx * d / len - dy / len * offset;
        const double y = shape[k].second + dy * d / len + dx / len * offset;
        out.push_back(geo.ToLonLat(x, y));
      }
    }
  }
  return out;
}

std::filesystem::path WriteCsv(const TempDir& dir, const std::vector<LonLat>& pts) {
  std::string text = "lon,lat\n";
  char buf[64];
  for (const LonLat& p : pts) {
    std::snprintf(buf, sizeof buf, "%.9f,%.9f\n", p.lon, p.lat);
    text += buf;
  }
  return dir.Write("track.csv", text);
}

TEST(GpsTrack, CsvTrackBecomesTheRouteItFollows) {
  TempDir dir;
  const auto csv = WriteCsv(dir, TrackAlong({"e1_0", "e2_0"}, 0.8));
  const auto file = dir.Write("s.yaml", "net: " + kGeoNet.string() + "\nego: {track: track.csv}\n");
  const Scenario s = Scenario::Load(file);
  EXPECT_EQ(s.ego.route, (std::vector<std::string>{"e1", "e2"}));
  EXPECT_EQ(s.ego.lane, 0);
  EXPECT_LT(s.ego.depart_pos, 5.0);
  const TrackMatch m = MatchGpsTrack(NetFile::Load(kGeoNet), csv, "test");
  EXPECT_NEAR(m.max_distance, 0.8, 0.05);  // the sideways push, measured back through PROJ
}

TEST(GpsTrack, GeoJsonTrackTheOtherWayMatchesTheOtherDirection) {
  TempDir dir;
  std::string coords;
  for (const LonLat& p : TrackAlong({"-e2_0", "-e1_0"}, 0.0)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s[%.9f, %.9f]", coords.empty() ? "" : ", ", p.lon, p.lat);
    coords += buf;
  }
  dir.Write("track.geojson", "{\"type\": \"Feature\", \"properties\": {}, \"geometry\": {\"type\": \"LineString\", "
                             "\"coordinates\": [" + coords + "]}}");
  const auto file = dir.Write("s.yaml", "net: " + kGeoNet.string() + "\nego: {track: track.geojson}\n");
  EXPECT_EQ(Scenario::Load(file).ego.route, (std::vector<std::string>{"-e2", "-e1"}));
}

void ExpectTrackError(const std::string& yaml, const std::string& needle, const TempDir& dir) {
  const auto file = dir.Write("bad.yaml", yaml);
  try {
    Scenario::Load(file);
    FAIL() << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ego.track"), std::string::npos) << e.what();
  }
}

TEST(GpsTrack, BadTracksAreClearErrors) {
  TempDir dir;
  WriteCsv(dir, TrackAlong({"e1_0"}, 40.0));  // 40 m off the road
  ExpectTrackError("net: " + kGeoNet.string() + "\nego: {track: track.csv}\n", "expected within 10 m", dir);
  ExpectTrackError("net: " + (SourceDir() / "networks/s_curve/s_curve.net.xml").string() + "\nego: {track: track.csv}\n",
                   "has no projection", dir);
  dir.Write("junk.csv", "lon,lat\n11.5,abc\n");
  ExpectTrackError("net: " + kGeoNet.string() + "\nego: {track: junk.csv}\n", "line 2: expected lon,lat", dir);
  dir.Write("one.csv", "11.58,48.14\n");
  ExpectTrackError("net: " + kGeoNet.string() + "\nego: {track: one.csv}\n", "at least 2 track points", dir);
  dir.Write("poly.geojson", "{\"type\": \"Polygon\", \"coordinates\": []}");
  ExpectTrackError("net: " + kGeoNet.string() + "\nego: {track: poly.geojson}\n", "expected a GeoJSON LineString", dir);
  ExpectTrackError("net: " + kGeoNet.string() + "\nego: {track: missing.csv}\n", "track file not found", dir);
}

}  // namespace
}  // namespace ft::test
