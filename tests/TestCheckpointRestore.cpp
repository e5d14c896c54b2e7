// Checkpoints (Simulation::archive_state): a simulation saved after k steps and restored into a
// fresh one set up the same way continues bitwise identically to the one that was never stopped,
// on every backend, for Standard SPH, the inside approach (SP2, interpolated-velocity motion) and
// the outside approach (IIB, velocity-vector motion with its motion filter), all with moving
// positions, dummy-node walls and neighbour-list rebuilds after the restart. A restore into a
// simulation of other particle counts is refused.

#include "TestCommon.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/SmoothingKernel.hpp>
#include <spsph/core/StressPointLayout.hpp>
#include <spsph/core/WallGeometry.hpp>
#include <spsph/core/materials/DruckerPrager.hpp>
#include <spsph/solver/StandardSphSolver.hpp>
#include <spsph/solver/StressParticleSolver.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace {

using spsph::Real;
using Kernel = spsph::CubicSplineKernel<2>;
constexpr Real dx = 0.1, h = 1.2 * dx;

/// A StateArchive in memory: what a checkpoint file holds, without the file.
class MemoryArchive final : public spsph::io::StateArchive {
 public:
  bool restoring() const override { return restoring_; }
  void start_restoring() { restoring_ = true; }
  void doubles(const std::string& name, std::vector<double>& values, std::size_t rows, std::size_t columns) override {
    entry(doubles_, name, values, rows, columns);
  }
  void integers(const std::string& name, std::vector<std::int64_t>& values, std::size_t rows,
                std::size_t columns) override {
    entry(integers_, name, values, rows, columns);
  }
  std::size_t size() const { return doubles_.size() + integers_.size(); }

 private:
  template <class T>
  void entry(std::map<std::string, std::vector<T>>& store, const std::string& name, std::vector<T>& values,
             std::size_t rows, std::size_t columns) {
    if (!restoring_) {
      ASSERT_EQ(store.count(name), 0u) << name << " stored twice";
      store[name] = values;
      return;
    }
    const auto it = store.find(name);
    if (it == store.end()) throw spsph::io::CheckpointMismatch("no " + name);
    if (it->second.size() != rows * columns) throw spsph::io::CheckpointMismatch(name + ": other shape");
    values = it->second;
  }
  bool restoring_ = false;
  std::map<std::string, std::vector<double>> doubles_;
  std::map<std::string, std::vector<std::int64_t>> integers_;
};

spsph::DruckerPrager soil() {
  spsph::DruckerPrager dp;
  dp.elastic.young_modulus = 1e6;
  dp.elastic.poisson_ratio = 0.3;
  dp.cohesion = 200;
  dp.friction_angle = 0.5;
  return dp;
}

/// A 12 x 6 block on the floor beside a wall, slumping under gravity and thrown sideways: it moves
/// enough for the Verlet lists to be rebuilt several times after the restart.
spsph::LatticeBlock<2> block(int nx = 12) {
  spsph::LatticeBlock<2> b;
  b.origin = {0.0, 0.0};
  b.count = {nx, 6};
  b.spacing = dx;
  b.density = 1850;
  return b;
}

const std::vector<spsph::WallSegment>& walls_geometry() {
  static const auto segments = spsph::wall_segments({{{0.0, 1.0}, {0.0, 0.0}, {4.0, 0.0}}});
  return segments;
}

template <class Settings>
Settings moving_settings() {
  Settings s;
  s.dt = 2e-4;
  s.smoothing_length = h;
  s.gravity[1] = -9.81;
  s.av_alpha = 0.1, s.av_beta = 0.1;
  s.update_positions = true;
  s.xsph_epsilon = 0.5;
  s.lattice_spacing = dx;
  return s;
}

template <class MS>
spsph::NodeSet<2, MS> thrown_nodes(int nx = 12) {
  auto nodes = spsph::make_lattice_nodes<2, MS>(block(nx));
  auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nodes.velocity);
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nodes.position);
  for (std::size_t i = 0; i < nodes.size(); ++i) u(i, 0) = 8.0 * x(i, 1), u(i, 1) = -2.0;  // sheared, thrown down
  Kokkos::deep_copy(nodes.velocity, u);
  return nodes;
}

template <class Solver, class Exec>
void attach_walls(Solver& solver) {
  using MS = typename Exec::memory_space;
  solver.set_walls(spsph::DummyWalls<2, MS>(Exec(), walls_geometry(),
                                            spsph::make_dummy_nodes(walls_geometry(), dx, 3, {dx / 2, dx / 2}, 1850.0),
                                            1.5, Kernel(h).support_radius() * 1.1));
}

enum class Variant { StandardSph, InsideSp2, OutsideIibVelocityVector };

template <class Exec>
struct Make {
  using MS = typename Exec::memory_space;
  using Standard = spsph::StandardSphSolver<2, spsph::DruckerPrager, Kernel, Exec>;
  using StressParticle = spsph::StressParticleSolver<2, spsph::DruckerPrager, Kernel, Exec>;

  static Standard standard(int nx = 12) {
    Standard s(thrown_nodes<MS>(nx), soil(), Kernel(h), moving_settings<spsph::StandardSphSettings<2>>(),
               spsph::NodeConstraints<2, MS>());
    attach_walls<Standard, Exec>(s);
    return s;
  }

  static StressParticle stress_particle(Variant v, int nx = 12, bool continuity_density = false) {
    auto settings = moving_settings<spsph::StressParticleSettings<2>>();
    settings.continuity_density = continuity_density;
    const auto nodes = thrown_nodes<MS>(nx);
    spsph::StressPointSet<2, MS> points;
    if (v == Variant::InsideSp2) {
      settings.point_motion = spsph::StressPointMotion::InterpolatedVelocity;
      points = spsph::make_inside_stress_points<2, MS>(block(nx), spsph::InsideConfiguration::SP2);
    } else {
      settings.point_motion = spsph::StressPointMotion::VelocityVector;
      settings.velocity_vector_radius = 0.25 * dx;
      settings.motion_filter_distance = 0.01;
      settings.motion_filter_steps = 7;  // a filter pass before and after the restart
      points = spsph::make_outside_stress_points<2, MS>(nodes, dx, spsph::OutsideConfiguration::IIB);
    }
    StressParticle s(nodes, points, soil(), Kernel(h), settings, spsph::NodeConstraints<2, MS>());
    attach_walls<StressParticle, Exec>(s);
    return s;
  }
};

template <class View>
std::vector<double> host_values(const View& v) {
  const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  std::vector<double> out;
  for (std::size_t i = 0; i < host.extent(0); ++i)
    for (std::size_t k = 0; k < host.extent(1); ++k) out.push_back(host(i, k));
  return out;
}

/// Every output field of every particle set, flattened.
template <class Solver>
std::vector<double> state_of(Solver& s) {
  auto& phase = s.phase_output(0);
  phase.refresh_for_output();
  std::vector<double> all;
  for (const auto& f : {phase.node_fields(), phase.stress_point_fields()}) {
    if (f.size() == 0) continue;
    for (const auto& v : {host_values(f.position), host_values(f.velocity), host_values(f.stress)})
      all.insert(all.end(), v.begin(), v.end());
    for (const auto& scalar : {f.plastic_strain, f.density}) {
      if (scalar.extent(0) == 0) continue;
      const auto values = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), scalar);
      for (std::size_t i = 0; i < values.extent(0); ++i) all.push_back(values(i));
    }
  }
  return all;
}

/// The largest accumulated plastic strain of the phase's stress carriers (nodes or stress-points).
template <class Solver>
double largest_plastic_strain(Solver& s) {
  auto& phase = s.phase_output(0);
  double largest = 0;
  for (const auto& f : {phase.node_fields(), phase.stress_point_fields()}) {
    if (f.plastic_strain.extent(0) == 0) continue;
    const auto eps_p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f.plastic_strain);
    for (std::size_t i = 0; i < eps_p.extent(0); ++i) largest = std::max(largest, double(eps_p(i)));
  }
  return largest;
}

template <class Backend>
class CheckpointRestore : public ::testing::Test {};
TYPED_TEST_SUITE(CheckpointRestore, spsph::test::BackendsInDims<2>, spsph::test::BackendName);

template <class Exec, class MakeSolver>
void expect_restart_is_exact(const MakeSolver& make, const char* what) {
  constexpr int before = 30, after = 60;
  auto whole = make();
  for (int s = 0; s < before + after; ++s) whole.step();

  auto first = make();
  for (int s = 0; s < before; ++s) first.step();
  MemoryArchive archive;
  first.archive_state(archive);
  const long builds_at_checkpoint = first.neighbour_list_builds();
  EXPECT_GT(archive.size(), 8u);
  // The plastic strain is part of the compared state: it must have grown, or its restore is untested
  // (perfectly plastic Drucker-Prager: no rate depends on it, so only the comparison can see it).
  EXPECT_GT(largest_plastic_strain(first), 0.0) << what << ": no plastic flow before the checkpoint";

  auto resumed = make();  // set up afresh: t = 0, lists of the initial positions
  archive.start_restoring();
  resumed.archive_state(archive);
  EXPECT_EQ(resumed.steps(), before);
  EXPECT_EQ(resumed.neighbour_list_builds(), builds_at_checkpoint);
  EXPECT_EQ(state_of(resumed), state_of(first)) << what << ": the restored state";
  for (int s = 0; s < after; ++s) resumed.step();

  EXPECT_EQ(resumed.steps(), whole.steps());
  EXPECT_EQ(resumed.time(), whole.time());
  EXPECT_GT(whole.neighbour_list_builds(), builds_at_checkpoint + 1) << what << ": no rebuild after the restart";
  EXPECT_EQ(resumed.neighbour_list_builds(), whole.neighbour_list_builds());
  const auto a = state_of(whole), b = state_of(resumed);
  ASSERT_EQ(a.size(), b.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.size(); ++k) differ += a[k] != b[k];  // bitwise: not even 1 ulp
  EXPECT_EQ(differ, 0u) << what << ": " << differ << " of " << a.size() << " values differ after the restart";
}

TYPED_TEST(CheckpointRestore, StandardSphContinuesBitwise) {
  using Exec = typename TypeParam::exec_space;
  expect_restart_is_exact<Exec>([] { return Make<Exec>::standard(); }, "Standard SPH");
}

TYPED_TEST(CheckpointRestore, InsideSp2ContinuesBitwise) {
  using Exec = typename TypeParam::exec_space;
  expect_restart_is_exact<Exec>([] { return Make<Exec>::stress_particle(Variant::InsideSp2); }, "inside SP2");
}

TYPED_TEST(CheckpointRestore, OutsideIibVelocityVectorContinuesBitwise) {
  using Exec = typename TypeParam::exec_space;
  expect_restart_is_exact<Exec>([] { return Make<Exec>::stress_particle(Variant::OutsideIibVelocityVector); },
                                "outside IIB velocity-vector");
}

TYPED_TEST(CheckpointRestore, StressParticleContinuityDensityContinuesBitwise) {
  using Exec = typename TypeParam::exec_space;
  for (const auto v : {Variant::InsideSp2, Variant::OutsideIibVelocityVector})
    expect_restart_is_exact<Exec>(
        [v] { return Make<Exec>::stress_particle(v, 12, true); },
        v == Variant::InsideSp2 ? "inside SP2, continuity density" : "outside IIB, continuity density");
}

TYPED_TEST(CheckpointRestore, RestoringIntoOtherParticleCountsIsRefused) {
  using Exec = typename TypeParam::exec_space;
  auto small = Make<Exec>::standard(12);
  small.step();
  MemoryArchive archive;
  small.archive_state(archive);
  archive.start_restoring();
  auto large = Make<Exec>::standard(14);
  EXPECT_THROW(large.archive_state(archive), spsph::io::CheckpointMismatch);
}

}  // namespace
