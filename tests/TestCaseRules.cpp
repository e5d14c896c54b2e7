// The cross-section rules the case reader owns since the phase redesign (each rule is checked in
// one place: io/src/CaseSections*.cpp): before, the driver checked them at run time, and `spsph
// validate` passed one of them (a displacement probe on stress-points) that `spsph run` then
// refused. Each is reported under its key, with its line where the key is in the file.

#include "BundledCaseText.hpp"

#include <spsph/io/CaseFile.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using spsph::io::CaseError;

std::string bundled(const std::string& name) { return spsph::test::bundled_case_text(name); }

void expect_error(const std::string& name, const std::vector<std::string>& overrides, const std::string& key,
                  const std::string& problem_part) {
  try {
    spsph::io::parse_case_string(bundled(name), name + ".toml", overrides);
    ADD_FAILURE() << "expected an error for " << key;
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.problem().find(problem_part), std::string::npos) << e.what();
  }
}

TEST(CaseRules, EitherSoilMethodTakesAContinuityDensity) {
  for (const char* name : {"slope_elastic_sp", "slope_elastic_std"})
    EXPECT_NO_THROW(spsph::io::parse_case_string(bundled(name), "s.toml", {"method.density=\"continuity\""})) << name;
}

TEST(CaseRules, DisplacementProbesNeedTheNodes) {
  for (const char* field : {"disp", "disp_x", "disp_y"})
    expect_error("slope_elastic_sp",
                 {"probe[0].set=\"stress_points\"", std::string("probe[0].field=\"") + field + "\""}, "probe[0].field",
                 "is a node quantity");
  EXPECT_NO_THROW(spsph::io::parse_case_string(bundled("slope_elastic_sp"), "s.toml",
                                               {"probe[0].set=\"stress_points\"", "probe[0].field=\"syy\""}));
}

TEST(CaseRules, AllWallsShareOneBetaMax) {
  const std::string two_walls = bundled("collapse_cohesive_coarse") + "\n[[wall]]\npoints = [[6.0, 0.0], [6.0, 3.0]]\n";
  EXPECT_NO_THROW(spsph::io::parse_case_string(two_walls, "c.toml"));
  try {
    spsph::io::parse_case_string(two_walls + "beta_max = 2.0\n", "c.toml");
    ADD_FAILURE() << "expected an error for wall[1].beta_max";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key(), "wall[1].beta_max") << e.what();
    EXPECT_NE(e.problem().find("all walls must use the same beta_max"), std::string::npos) << e.what();
  }
}

}  // namespace
