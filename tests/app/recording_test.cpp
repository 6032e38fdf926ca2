// Recordings and replays: exact reproduction, screenshots under Xvfb, lon/lat through PROJ, bad folders.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "plugin/scenario/net_file.h"
#include "plugin/sumo/geo.h"
#include "plugin/sumo/session.h"
#include "tests/common/test_util.h"

namespace ft::test {
namespace {

std::string Read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::filesystem::path Record(const TempDir& dir, const std::string& scenario) {
  const auto rec = dir.path() / "rec";
  const CommandResult r = RunFrenettrack("run " + (SourceDir() / "scenarios" / scenario).string() +
                                         " --controller pure_pursuit --record " + rec.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return rec;
}

TEST(Recording, HoldsEveryFileAndReplayReproducesIt) {
  TempDir dir;
  const auto rec = Record(dir, "default.yaml");
  for (const char* f : {"scenario.json", "trajectory.csv", "metrics.json", "fcd.xml", "ego.geojson", "reference.geojson"}) {
    EXPECT_GT(std::filesystem::file_size(rec / f), 100u) << f;
  }
  EXPECT_FALSE(std::filesystem::exists(rec / ".fcd.xml.partial"));
  const CommandResult r = RunFrenettrack("replay " + rec.string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("reproduced"), std::string::npos) << r.out;
  // SUMO has the ego where it was recorded, to the printed digit.
  const auto pos = r.out.find("ego        at most ");
  ASSERT_NE(pos, std::string::npos) << r.out;
  EXPECT_LE(std::stod(r.out.substr(pos + 18)), 1e-6) << r.out;
}

// Replays reproduce where the ego's hand-over to SUMO is hardest: a road over itself with route-file flows
// (placed on its lane near the crossing, so SUMO has it millimetres from the model's pose), and a real
// OSM net with generated traffic; each controller drives a different trajectory.
class ReplayEverywhere : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(ReplayEverywhere, ReproducesTheRecordedFcdExactly) {
  const auto& [scenario, controller] = GetParam();
  TempDir dir;
  const auto rec = dir.path() / "rec";
  const CommandResult run = RunFrenettrack("run " + (SourceDir() / "scenarios" / scenario).string() + " --controller " +
                                           controller + " --seed 2 --record " + rec.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const CommandResult r = RunFrenettrack("replay " + rec.string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("\nreproduced"), std::string::npos) << r.out;
  const auto pos = r.out.find("ego        at most ");
  ASSERT_NE(pos, std::string::npos) << r.out;
  EXPECT_LE(std::stod(r.out.substr(pos + 18)), 1e-6) << r.out;
  EXPECT_NE(r.out.find("max deviation 0.00e+00 m\n"), std::string::npos) << r.out;  // and no row missing
}

INSTANTIATE_TEST_SUITE_P(Nets, ReplayEverywhere,
                         ::testing::Combine(::testing::Values("overpass.yaml", "corpus/acosta.yaml"),
                                            ::testing::Values("mpc", "ddpg", "pure_pursuit")),
                         [](const auto& p) {
                           std::string name = std::get<0>(p.param) + "_" + std::get<1>(p.param);
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });

TEST(Recording, ReplayReportsADivergence) {
  TempDir dir;
  const auto rec = Record(dir, "default.yaml");
  // Move one background car by 5 cm in the recorded FCD: the replay no longer matches it.
  std::string fcd = Read(rec / "fcd.xml");
  const auto at = fcd.find("id=\"fwd_car.1\" x=\"");
  ASSERT_NE(at, std::string::npos);
  const auto value = at + std::string("id=\"fwd_car.1\" x=\"").size();
  const auto end = fcd.find('"', value);
  fcd.replace(value, end - value, std::to_string(std::stod(fcd.substr(value, end - value)) + 0.05));
  std::ofstream(rec / "fcd.xml", std::ios::binary) << fcd;
  const CommandResult r = RunFrenettrack("replay " + rec.string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("DIVERGED: fwd_car.1"), std::string::npos) << r.out;
}

// Width and height from a PNG's IHDR chunk.
bool PngSize(const std::filesystem::path& p, int* w, int* h) {
  const std::string b = Read(p);
  if (b.size() < 24 || b.compare(1, 3, "PNG") != 0) return false;
  const auto be = [&](size_t o) {
    return (static_cast<unsigned char>(b[o]) << 24) | (static_cast<unsigned char>(b[o + 1]) << 16) |
           (static_cast<unsigned char>(b[o + 2]) << 8) | static_cast<unsigned char>(b[o + 3]);
  };
  *w = static_cast<int>(be(16));
  *h = static_cast<int>(be(20));
  return true;
}

TEST(Recording, GuiReplayUnderXvfbWritesScreenshots) {
  TempDir dir;
  const auto rec = Record(dir, "default.yaml");
  const auto shots = dir.path() / "shots";
  const std::string cmd = "xvfb-run -a -s '-screen 0 1280x1024x24' " + std::string(FT_BINARY) + " replay " +
                          rec.string() + " --gui --screenshots " + shots.string() +
                          " --screenshot-every 150 > " + (dir.path() / "out").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << Read(dir.path() / "out");
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(shots)) {
    int w = 0, h = 0;
    ASSERT_TRUE(PngSize(e.path(), &w, &h)) << e.path();
    EXPECT_EQ(w, 800);
    EXPECT_EQ(h, 600);
    EXPECT_GT(std::filesystem::file_size(e.path()), 2000u);  // a picture, not an empty frame
    ++n;
  }
  EXPECT_GE(n, 3);
}

TEST(Recording, RunGuiChoosesTraciItself) {
  TempDir dir;
  const std::string cmd = "xvfb-run -a -s '-screen 0 1280x1024x24' " + std::string(FT_BINARY) +
                          " run --gui --controller mpc > " + (dir.path() / "out").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << Read(dir.path() / "out");
  const std::string out = Read(dir.path() / "out");
  EXPECT_NE(out.find("(seed 42, traci)"), std::string::npos) << out;
  EXPECT_NE(out.find("route completed"), std::string::npos) << out;
}

TEST(Recording, GeoJsonIsLonLatAndRoundTripsThroughProj) {
  TempDir dir;
  const auto rec = Record(dir, "geo_road.yaml");
  const NetFile net = NetFile::Load(SourceDir() / "networks/geo_road/geo_road.net.xml");
  const Geo geo(net.location().proj_parameter, net.location().offset_x, net.location().offset_y, "test");
  ASSERT_TRUE(geo.valid());
  std::ifstream in(rec / "ego.geojson");
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto& coords = j["features"][0]["geometry"]["coordinates"];
  std::ifstream csv(rec / "trajectory.csv");
  std::string line;
  std::getline(csv, line);
  size_t i = 0;
  double worst = 0.0;
  while (std::getline(csv, line) && i < coords.size()) {
    std::stringstream ss(line);
    std::string t, xs, ys;
    std::getline(ss, t, ',');
    std::getline(ss, xs, ',');
    std::getline(ss, ys, ',');
    const double lon = coords[i][0].get<double>(), lat = coords[i][1].get<double>();
    EXPECT_NEAR(lon, 11.582, 0.01);
    EXPECT_NEAR(lat, 48.141, 0.01);
    double x = 0, y = 0;
    geo.FromLonLat({lon, lat}, &x, &y);
    worst = std::max(worst, std::hypot(x - std::stod(xs), y - std::stod(ys)));
    ++i;
  }
  EXPECT_GT(i, 100u);
  EXPECT_LT(worst, 0.01);  // 1 cm
}

TEST(Geo, AgreesWithSumosOwnConversion) {
  const auto net_file = SourceDir() / "networks/geo_road/geo_road.net.xml";
  const NetFile net = NetFile::Load(net_file);
  const Geo geo(net.location().proj_parameter, net.location().offset_x, net.location().offset_y, "test");
  auto session = CreateSession(Backend::kLibsumo);
  session->Load({"--net-file", net_file.string(), "--no-step-log", "true"});
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {120.5, 33.3}, {300, 240}}) {
    const LonLat ours = geo.ToLonLat(x, y);
    const auto sumo = session->ConvertGeo(x, y);
    EXPECT_NEAR(ours.lon, sumo.first, 1e-8);
    EXPECT_NEAR(ours.lat, sumo.second, 1e-8);
  }
  session->Close();
  // A net without a projection has none.
  const Geo none("!", 0, 0, "test");
  EXPECT_FALSE(none.valid());
  EXPECT_THROW(Geo("+proj=nonsense", 0, 0, "x.net.xml"), std::exception);
}

TEST(Recording, BadFoldersAreClearErrors) {
  TempDir dir;
  const auto rec = Record(dir, "default.yaml");
  const auto copy = [&](const std::string& name) {
    const auto to = dir.path() / name;
    std::filesystem::copy(rec, to, std::filesystem::copy_options::recursive);
    return to;
  };
  const struct {
    std::string name, change, expected;
  } cases[] = {
      {"no_fcd", "rm fcd.xml", "fcd.xml is missing"},
      {"no_csv", "rm trajectory.csv", "trajectory.csv is missing"},
      {"bad_csv", "echo '1,2,three' >> trajectory.csv", "trajectory.csv: line"},
      {"short_csv", "echo '1,2,3' >> trajectory.csv", "expected 13 columns"},
      {"bad_header", "echo '{\"seed\": 1}' > scenario.json", "scenario.json is not a FrenetTrack recording header"},
      {"bad_fcd", "echo 'not xml <' > fcd.xml", "fcd.xml is not readable XML"},
  };
  for (const auto& c : cases) {
    const auto d = copy(c.name);
    ASSERT_EQ(std::system(("cd " + d.string() + " && " + c.change).c_str()), 0);
    const CommandResult r = RunFrenettrack("replay " + d.string());
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.out << r.err;
    EXPECT_EQ(LineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(d.string()), std::string::npos) << r.err;
  }
  EXPECT_EQ(RunFrenettrack("replay " + (dir.path() / "nowhere").string()).exit_code, 2);
}

}  // namespace
}  // namespace ft::test
