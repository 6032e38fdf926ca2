// `frenettrack test`: criteria checked on real headless runs, exit codes, and the JUnit report.
#include <gtest/gtest.h>

#include <pugixml.hpp>

#include "tests/common/test_util.h"

namespace ft::test {
namespace {

std::string Scenario(const std::string& criteria, const std::string& extra = "") {
  return "net: " + (SourceDir() / "networks/s_curve/s_curve.net.xml").string() + "\nroutes: [" +
         (SourceDir() / "scenarios/s_curve.rou.xml").string() +
         "]\nego: {route: [e1, e2], depart_pos: 40, speed: 12}\nseed: 3\ncontroller: pure_pursuit\n" + extra +
         "criteria:\n" + criteria;
}

// Checks the common JUnit shape and returns the number of <failure> and <error> elements.
void ExpectJUnitShape(const std::filesystem::path& file, int* failures, int* errors) {
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(file.c_str())) << file;
  const pugi::xml_node root = doc.child("testsuites");
  ASSERT_TRUE(root);
  for (const char* a : {"tests", "failures", "errors", "time"}) ASSERT_TRUE(root.attribute(a)) << a;
  int tests = 0;
  *failures = *errors = 0;
  for (const pugi::xml_node suite : root.children("testsuite")) {
    for (const char* a : {"name", "tests", "failures", "errors", "time"}) ASSERT_TRUE(suite.attribute(a)) << a;
    int suite_tests = 0, suite_failures = 0;
    for (const pugi::xml_node tc : suite.children("testcase")) {
      for (const char* a : {"classname", "name", "time"}) ASSERT_TRUE(tc.attribute(a)) << a;
      ++suite_tests;
      if (const pugi::xml_node f = tc.child("failure")) {
        ASSERT_TRUE(f.attribute("message"));
        ++suite_failures;
      }
      if (tc.child("error")) ++*errors;
    }
    EXPECT_EQ(suite.attribute("tests").as_int(), suite_tests);
    EXPECT_EQ(suite.attribute("failures").as_int(), suite_failures);
    tests += suite_tests;
    *failures += suite_failures;
  }
  EXPECT_EQ(root.attribute("tests").as_int(), tests);
  EXPECT_EQ(root.attribute("failures").as_int(), *failures);
  EXPECT_EQ(root.attribute("errors").as_int(), *errors);
}

TEST(TestRunner, BundledSuitePassesWithJUnit) {
  TempDir dir;
  const auto junit = dir.path() / "suite.xml";
  const CommandResult r =
      RunFrenettrack("test " + (SourceDir() / "scenarios/tests").string() + " --jobs 2 --junit " + junit.string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" 0 failed"), std::string::npos) << r.out;
  int failures = -1, errors = -1;
  ExpectJUnitShape(junit, &failures, &errors);
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(errors, 0);
}

TEST(TestRunner, ViolatedCriterionFailsWithValueAndBound) {
  TempDir dir;
  const auto file = dir.Write("strict.yaml", Scenario("  lateral_rmse_m: {max: 0.000001}\n  collisions: {eq: 0}\n"));
  const auto junit = dir.path() / "j.xml";
  const CommandResult r = RunFrenettrack("test " + file.string() + " --junit " + junit.string());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("FAIL lateral_rmse_m = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(max 1e-06)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("PASS collisions = 0 (eq 0)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 passed, 1 failed"), std::string::npos) << r.out;
  int failures = -1, errors = -1;
  ExpectJUnitShape(junit, &failures, &errors);
  EXPECT_EQ(failures, 1);
  pugi::xml_document doc;
  doc.load_file(junit.c_str());
  const std::string message =
      doc.child("testsuites").child("testsuite").find_child([](pugi::xml_node n) { return n.child("failure"); })
          .child("failure").attribute("message").value();
  EXPECT_NE(message.find("expected max 1e-06"), std::string::npos) << message;
}

// `test --shield` runs every scenario with the shield on: a criterion on it fails without and passes with.
TEST(TestRunner, ShieldFlagRunsEachScenarioWithTheShield) {
  TempDir dir;
  const auto file = dir.Write("shielded.yaml", Scenario("  shield: {eq: true}\n  shield_time_share: {max: 0.05}\n"));
  const CommandResult off = RunFrenettrack("test " + file.string());
  EXPECT_EQ(off.exit_code, 1) << off.out << off.err;
  EXPECT_NE(off.out.find("FAIL shield = false (eq true)"), std::string::npos) << off.out;
  const CommandResult on = RunFrenettrack("test " + file.string() + " --shield");
  EXPECT_EQ(on.exit_code, 0) << on.out << on.err;
  EXPECT_NE(on.out.find("PASS shield = true (eq true)"), std::string::npos) << on.out;
}

TEST(TestRunner, MalformedCriteriaAreClearErrors) {
  TempDir dir;
  const struct {
    std::string criteria, expected;
  } cases[] = {
      {"  lateral_rmse: {max: 0.1}\n", "criteria.lateral_rmse: unknown metric"},
      {"  lateral_rmse_m: {below: 0.1}\n", "criteria.lateral_rmse_m.below: unknown key"},
      {"  lateral_rmse_m: {max: small}\n", "criteria.lateral_rmse_m.max: expected a number"},
      {"  completed: {max: 1}\n", "completed is true or false: use eq"},
      {"  completed: {eq: 3}\n", "criteria.completed.eq: expected true or false"},
      {"  lateral_rmse_m: {}\n", "criteria.lateral_rmse_m: expected at least one of max, min, eq"},
      {"  lateral_rmse_m: 0.1\n", "criteria.lateral_rmse_m: expected a mapping"},
      {"  - lateral_rmse_m\n", "criteria: expected a mapping"},
  };
  for (const auto& c : cases) {
    const auto file = dir.Write("bad.yaml", Scenario(c.criteria));
    const CommandResult r = RunFrenettrack("test " + file.string());
    EXPECT_EQ(r.exit_code, 2) << c.criteria << r.out;
    EXPECT_EQ(LineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.criteria << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;  // nothing ran
  }
  const auto none = dir.Write("none.yaml", Scenario("").substr(0, Scenario("").find("criteria:")));
  const CommandResult r = RunFrenettrack("test " + none.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("criteria: required"), std::string::npos) << r.err;
  EXPECT_EQ(RunFrenettrack("test /no/such/folder").exit_code, 2);
  EXPECT_EQ(RunFrenettrack("test " + none.string() + " --jobs 0").exit_code, 2);
}

TEST(TestRunner, AFailedRunIsAnErrorNotAPass) {
  TempDir dir;
  const auto file = dir.Write("broken.yaml", Scenario("  collisions: {eq: 0}\n", "sumo_args: [\"--no-such-option\"]\n"));
  const auto junit = dir.path() / "j.xml";
  const CommandResult r = RunFrenettrack("test " + file.string() + " --junit " + junit.string());
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("ERROR"), std::string::npos) << r.out;
  int failures = -1, errors = -1;
  ExpectJUnitShape(junit, &failures, &errors);
  EXPECT_EQ(errors, 1);
}

}  // namespace
}  // namespace ft::test
