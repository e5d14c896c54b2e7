// Case-file keys of the run-out features: [[wall]], artificial stress, particle shifting, the AV
// sound speed, the stress-point adaptations, stress-point XSPH and configuration IIIA; each bad
// value is reported under its key.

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

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "no '" << from << "' in the case";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void expect_error(const std::string& text, const std::string& key, const std::string& problem_part,
                  const std::vector<std::string>& overrides = {}) {
  try {
    spsph::io::parse_case_string(text, "case.toml", overrides);
    ADD_FAILURE() << "expected an error for " << key;
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.problem().find(problem_part), std::string::npos) << e.what();
  }
}

const std::string kWall = "points = [[0.0, 2.5], [0.0, 0.0], [12.0, 0.0]]";

TEST(CaseFileWalls, CollapseCaseReadsWallsAndAvSoundSpeed) {
  const auto c = spsph::io::parse_case_string(bundled("collapse_cohesive_coarse"), "case.toml");
  ASSERT_EQ(c.walls.size(), 1u);
  EXPECT_EQ(c.walls[0].points.size(), 3u);
  EXPECT_EQ(c.walls[0].layers, 3);
  EXPECT_DOUBLE_EQ(c.walls[0].beta_max, 1.5);
  EXPECT_FALSE(c.walls[0].repulsive_force);
  EXPECT_DOUBLE_EQ(c.method.av_sound_speed, 600.0);
  EXPECT_FALSE(c.method.artificial_stress.enabled);
  const auto as = spsph::io::parse_case_string(bundled("collapse_cohesive_coarse"), "case.toml",
                                               {"method.artificial_stress.epsilon=0.3"});
  EXPECT_TRUE(as.method.artificial_stress.enabled);
  EXPECT_DOUBLE_EQ(as.method.artificial_stress.epsilon, 0.3);
  EXPECT_DOUBLE_EQ(as.method.artificial_stress.exponent, 2.5);
  const auto sp = spsph::io::parse_case_string(bundled("collapse_cohesive_coarse_sp"), "case.toml");
  EXPECT_TRUE(sp.stress_points.boundary_adaptation);
  EXPECT_TRUE(sp.stress_points.isolated_adaptation);
  EXPECT_DOUBLE_EQ(sp.stress_points.adaptation_speed, 0.4);
}

TEST(CaseFileWalls, BadWallsNameTheKey) {
  const std::string base = bundled("collapse_cohesive_coarse");
  expect_error(replaced(base, kWall, "points = [[0.0, 2.5]]"), "wall[0].points", "at least 2 points");
  expect_error(replaced(base, kWall, "points = [[0.0, 2.5], [0.0, 2.5]]"), "wall[0].points", "coincide");
  expect_error(replaced(base, kWall, "points = [[0.0, 2.5, 1.0], [0.0, 0.0]]"), "wall[0].points[0]", "2 values");
  expect_error(replaced(base, kWall, kWall + "\nlayers = 2"), "wall[0].layers", "kernel support");
  expect_error(replaced(base, kWall, kWall + "\nbeta_max = 0.5"), "wall[0].beta_max", "[1, 10]");
  expect_error(replaced(base, kWall, kWall + "\nbeta = 1.5"), "wall[0].beta", "unknown key");
  expect_error(base, "wall[0]", "cspm", {"method.cspm=true"});
}

TEST(CaseFileWalls, TreatmentsAreCheckedAgainstTheMethod) {
  const std::string sp = bundled("collapse_cohesive_coarse_sp");
  expect_error(sp, "method.artificial_stress", "Standard SPH", {"method.artificial_stress.epsilon=0.5"});
  const std::string std_case = bundled("collapse_cohesive_coarse");
  expect_error(std_case, "method.artificial_stress.epsilon", "> 0", {"method.artificial_stress.epsilon=0"});
  expect_error(std_case, "method.particle_shifting", "update_positions",
               {"method.particle_shifting.coefficient=5", "method.update_positions=false"});
  expect_error(std_case, "method.artificial_viscosity.sound_speed", ">= 0",
               {"method.artificial_viscosity.sound_speed=-1"});
  expect_error(sp, "stress_points.adaptation_speed", ">= 0", {"stress_points.adaptation_speed=-0.1"});
}

TEST(CaseFileWalls, StressPointXsphFollowsTheNodesXsphAndIsChecked) {
  const std::string inside = bundled("collapse_noncohesive_coarse_inside");
  const auto c = spsph::io::parse_case_string(inside, "case.toml", {"method.xsph_epsilon=0.5"});
  EXPECT_TRUE(c.stress_points.xsph);  // on by default: stress-points take the nodes' XSPH moves
  EXPECT_FALSE(
      spsph::io::parse_case_string(inside, "case.toml", {"method.xsph_epsilon=0.5", "stress_points.xsph=false"})
          .stress_points.xsph);
  // Asked for explicitly where it cannot act: no XSPH on the nodes, or stress-points that follow
  // their owner node.
  expect_error(inside, "stress_points.xsph", "method.xsph_epsilon > 0", {"stress_points.xsph=true"});
  expect_error(bundled("collapse_cohesive_coarse_sp"), "stress_points.xsph", "interpolated_velocity",
               {"stress_points.xsph=true"});
  EXPECT_NO_THROW(
      spsph::io::parse_case_string(bundled("collapse_cohesive_coarse_sp"), "case.toml", {"stress_points.xsph=false"}));
}

TEST(CaseFileWalls, ConfigurationIIIAIsTwoDimensional) {
  const auto c = spsph::io::parse_case_string(bundled("collapse_noncohesive_coarse_sp"), "case.toml",
                                              {"stress_points.configuration=\"IIIA\""});
  EXPECT_EQ(c.stress_points.configuration, "IIIA");
  expect_error(bundled("bar1d_dyka1995_sp"), "stress_points.configuration", "2D only",
               {"stress_points.configuration=\"IIIA\""});
  expect_error(bundled("collapse_noncohesive_coarse_sp"), "stress_points.configuration", "IIIA",
               {"stress_points.configuration=\"IIIB\""});
}

}  // namespace
