// Clipped lattice blocks: `block.annulus` keeps the nodes at a distance r from its centre with
// r_i <= r < r_o. References from outside the code: PySPH's rings example (pysph.examples.
// solid_mech.rings, PySPH 1.0b1) builds its ring the same way from numpy.mgrid over [-r_o, r_o)
// with dx = 0.5 mm, r_i = 30 mm, r_o = 40 mm and prints 17592 particles for its two rings, 8796
// each; a disc holds pi R^2 / dx^2 nodes to within the lattice's boundary error (Gauss's circle
// problem: far below the perimeter's 2 pi R / dx).

#include <spsph/io/CaseFile.hpp>
#include <spsph/solver/RunCase.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string ring_case(const std::string& block, const std::string& method = "name = \"standard_sph\"") {
  return R"(
dim = 2
dx = 0.0005
[[block]]
)" + block +
         R"(
[material]
model = "linear_elastic"
density = 1.0
young_modulus = 1e7
poisson_ratio = 0.3975
[method]
)" + method +
         R"(
[time]
end_time = 1e-8
dt = 1e-8
)";
}

spsph::io::RunSummary run_one_step(const std::string& text, const std::string& tag) {
  const auto config = spsph::io::parse_case_string(text, tag + ".toml");
  spsph::RunOptions options;
  options.output_directory = fs::temp_directory_path() / ("spsph_block_shapes_" + tag);
  fs::remove_all(options.output_directory);
  options.max_steps = 1;
  return spsph::run_case(config, options).summary;
}

const std::string pysph_ring = R"(
origin = [-0.04, -0.04]
count = [160, 160]
face_volume_fractions = false
annulus = { centre = [0.0, 0.0], inner_radius = 0.03, outer_radius = 0.04 })";

TEST(BlockShapes, AnnulusKeepsTheNodesOfPySPHsRing) {
  const auto summary = run_one_step(ring_case(pysph_ring), "pysph_ring");
  EXPECT_EQ(summary.n_nodes, 8796u) << "PySPH's rings example: 17592 particles in two rings";
}

TEST(BlockShapes, DiscHoldsItsAreaInNodes) {
  // A disc of R = 20 dx (inner radius 0 by default) on a cell-centred lattice.
  const double dx = 0.0005, R = 20 * dx;
  const auto summary = run_one_step(ring_case(R"(
origin = [-0.0125, -0.0125]
count = [50, 50]
placement = "cell_centred"
annulus = { centre = [0.0, 0.0], outer_radius = 0.01 })"),
                                    "disc");
  const double area_nodes = M_PI * R * R / (dx * dx);  // 1256.6
  EXPECT_NEAR(static_cast<double>(summary.n_nodes), area_nodes, 0.02 * area_nodes);
  EXPECT_LT(static_cast<double>(summary.n_nodes), 50.0 * 50.0);  // the clipped corners are gone
}

void expect_case_error(const std::string& text, const std::string& key, const std::string& part) {
  try {
    spsph::io::parse_case_string(text, "bad.toml");
    ADD_FAILURE() << "expected an error for " << key;
  } catch (const spsph::io::CaseError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.problem().find(part), std::string::npos) << e.what();
  }
}

TEST(BlockShapes, BadAnnuliAreRefusedUnderTheirKeys) {
  const std::string start = "origin = [0.0, 0.0]\ncount = [10, 10]\n";
  expect_case_error(ring_case(start + "annulus = { centre = [0.0, 0.0], inner_radius = 0.004, outer_radius = 0.003 }"),
                    "block[0].annulus.outer_radius", "greater than inner_radius");
  expect_case_error(ring_case(start + "annulus = { centre = [0.0, 0.0], inner_radius = 0.001 }"),
                    "block[0].annulus.outer_radius", "");
  expect_case_error(ring_case(start + "annulus = { inner_radius = 0.0, outer_radius = 0.003 }"),
                    "block[0].annulus.centre", "");
  expect_case_error(ring_case(start + "annulus = { centre = [0.0, 0.0], outer_radius = 0.003, radius = 1.0 }"),
                    "block[0].annulus.radius", "");
  expect_case_error(ring_case(start + "annulus = { centre = [0.0, 0.0], inner_radius = -1.0, outer_radius = 0.003 }"),
                    "block[0].annulus.inner_radius", ">= 0");
}

TEST(BlockShapes, AnAnnulusOutsideTheBlockLeavesNoNodesAndSaysSo) {
  const auto config = spsph::io::parse_case_string(
      ring_case("origin = [0.0, 0.0]\ncount = [10, 10]\nannulus = { centre = [1.0, 1.0], outer_radius = 0.01 }"),
      "empty.toml");
  spsph::RunOptions options;
  options.output_directory = fs::temp_directory_path() / "spsph_block_shapes_empty";
  fs::remove_all(options.output_directory);
  EXPECT_THROW(spsph::run_case(config, options), spsph::CaseSetupError);
}

TEST(BlockShapes, TheInsideApproachRefusesAnAnnulus) {
  // The inside approach puts stress-points in every quad of the block's lattice.
  const auto config = spsph::io::parse_case_string(
      ring_case(pysph_ring, "name = \"stress_particle_sph\"\n[stress_points]\napproach = \"inside\""), "inside.toml");
  spsph::RunOptions options;
  options.output_directory = fs::temp_directory_path() / "spsph_block_shapes_inside";
  fs::remove_all(options.output_directory);
  try {
    spsph::run_case(config, options);
    ADD_FAILURE() << "the inside approach took an annulus";
  } catch (const spsph::CaseSetupError& e) {
    EXPECT_NE(std::string(e.what()).find("block[0].annulus"), std::string::npos) << e.what();
  }
}

}  // namespace
