#include "plugin/app/frenet_csv.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "common/format.h"
#include "common/parse.h"
#include "plugin/app/commands.h"
#include "plugin/geometry/frenet.h"
#include "plugin/geometry/path_matcher.h"
#include "plugin/scenario/net_file.h"
#include "plugin/scenario/route_reference.h"
#include "plugin/scenario/scenario.h"

namespace ft {
namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\r')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string Cell(double v) { return std::isfinite(v) ? Num(v, 9) : "nan"; }

}  // namespace

FrenetCsvReference::FrenetCsvReference(const std::filesystem::path& scenario_file) {
  const Scenario scenario = Scenario::Load(scenario_file);
  if (scenario.ego.route.empty()) {
    throw InputError(scenario_file.string() + ": ego.route: the frenet command needs an explicit route");
  }
  const NetFile net = NetFile::Load(scenario.net);
  const RouteReference ref = BuildRouteReference(net, scenario.ego.route, scenario.ego.lane, scenario.ego.depart_pos,
                                                 scenario_file.string() + ": ego.route",
                                                 scenario.ReferenceFor(scenario.ego));
  line = ref.line;
  matcher = std::make_unique<PathMatcher>(line);
}

FrenetCsvReference::~FrenetCsvReference() = default;

std::string ConvertFrenetRows(const FrenetCsvReference& reference, std::istream& in, const std::string& input_name,
                              bool inverse, long* converted) {
  const ReferenceLine& road = reference.line;
  const PathMatcher& matcher = *reference.matcher;
  const std::vector<std::string> names = inverse ? std::vector<std::string>{"s", "l", "l_prime"}
                                                 : std::vector<std::string>{"x", "y", "heading", "v", "a"};
  const size_t required = 2;
  std::ostringstream out;
  out << (inverse ? "x,y,heading\n" : "s,l,s_dot,l_dot,l_prime,dtheta,kappa_r\n");
  std::string line;
  long line_no = 0, rows = 0;
  double hint = NAN;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = SplitCsv(line);
    double first = 0.0;
    if (line_no == 1 && !cells.empty() && !ParseFinite(cells[0], &first)) continue;  // a header row
    if (cells.size() < required || cells.size() > names.size()) {
      throw InputError(input_name + ": line " + std::to_string(line_no) + ": expected " +
                       std::to_string(required) + " to " + std::to_string(names.size()) + " columns (" +
                       names[0] + "," + names[1] + "[," + names[2] + (inverse ? "" : ",v,a") + "]), got " +
                       std::to_string(cells.size()));
    }
    std::vector<double> v(names.size(), NAN);
    for (size_t c = 0; c < cells.size(); ++c) {
      if (!ParseFinite(cells[c], &v[c])) {
        throw InputError(input_name + ": line " + std::to_string(line_no) + ": column '" + names[c] +
                         "': expected a finite number, got '" + cells[c] + "'");
      }
    }
    if (inverse) {
      const ReferencePoint r = road.At(v[0]);
      FrenetState f;
      f.s = v[0];
      f.l = v[1];
      f.l_prime = std::isnan(v[2]) ? 0.0 : v[2];
      const CartesianState c = ToCartesian(r, f);
      out << Cell(c.x) << ',' << Cell(c.y) << ',' << Cell(c.theta) << '\n';
    } else {
      const double heading = v[2];
      const MatchResult m = matcher.Match({v[0], v[1]}, heading, hint);
      hint = m.ref.s;
      CartesianState c;
      c.x = v[0];
      c.y = v[1];
      c.theta = std::isnan(heading) ? m.ref.theta : heading;
      c.v = std::isnan(v[3]) ? 0.0 : v[3];
      c.a = std::isnan(v[4]) ? 0.0 : v[4];
      const FrenetState f = ToFrenet(m.ref, c);
      const bool known_heading = !std::isnan(heading), known_v = !std::isnan(v[3]);
      out << Cell(f.s) << ',' << Cell(m.l) << ',' << Cell(known_heading && known_v ? f.s_dot : NAN) << ','
          << Cell(known_heading && known_v ? f.l_dot : NAN) << ',' << Cell(known_heading ? f.l_prime : NAN) << ','
          << Cell(known_heading ? f.dtheta : NAN) << ',' << Cell(m.ref.kappa) << '\n';
    }
    ++rows;
  }
  *converted = rows;
  return out.str();
}


long ConvertFrenetCsv(const std::filesystem::path& scenario_file, const std::filesystem::path& input,
                      const std::filesystem::path& output, bool inverse) {
  const FrenetCsvReference reference(scenario_file);
  std::ifstream in(input);
  if (!in) throw InputError(input.string() + ": cannot open the input CSV");
  long rows = 0;
  const std::string text = ConvertFrenetRows(reference, in, input.string(), inverse, &rows);
  WriteFileAtomic(output, text);
  return rows;
}

void AddFrenetCommand(CLI::App& app, CommandAction& action) {
  struct Args {
    std::string scenario, in, out;
    bool inverse = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("frenet", "Convert CSV points between Cartesian and Frenet frames");
  cmd->add_option("--scenario", a->scenario, "Scenario whose ego route gives the reference")->required();
  cmd->add_option("--input", a->in, "Input CSV: x,y[,heading,v,a] (or s,l[,l_prime] with --inverse)")->required();
  cmd->add_option("--output", a->out, "Output CSV: s,l,s_dot,l_dot,l_prime,dtheta,kappa_r (or x,y,heading)")
      ->required();
  cmd->add_flag("--inverse", a->inverse, "Frenet to Cartesian");
  cmd->callback([a, &action] {
    action = [a] {
      const long rows = ConvertFrenetCsv(a->scenario, a->in, a->out, a->inverse);
      std::printf("frenet: %ld rows written to %s\n", rows, a->out.c_str());
      return kExitOk;
    };
  });
}

}  // namespace ft
