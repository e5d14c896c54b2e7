#pragma once
// The water phase of the two-phase model (thesis Chapter 8): weakly compressible, inviscid SPH on
// its own set of nodes. Integrated state: velocity and density of the water nodes, and the density
// of the dummy nodes behind the walls (Dalrymple & Knio 2001). Pressure comes from Tait's equation
// (core/materials/TaitWater.hpp); the rates are kernels/WaterRates.hpp. Alone (phi_w = 1) it is a
// plain WCSPH free-surface solver, the reduction used for the water column (Section 8.5, L2867).
//
// Per RK4 stage: p = EOS(rho) on nodes and dummies -> water rates (8.38), (8.48) and dummy density
// rates -> (couplings add theirs) -> stage update -> dummy densities kept >= rho_w0.
// Once per step: x^{t+dt} = x^t + dt (u^t + u^{t+dt}) / 2 (8.56 with 4.113; XSPH optional), then
// the neighbour lists (Verlet skin) and pair data.

#include <spsph/core/NodeSet.hpp>
#include <spsph/core/StressLayout.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/core/materials/TaitWater.hpp>
#include <spsph/kernels/CellGrid.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/PositionUpdate.hpp>
#include <spsph/kernels/WaterRates.hpp>
#include <spsph/solver/DummyWalls.hpp>
#include <spsph/solver/PhaseOutput.hpp>
#include <spsph/solver/PhaseStage.hpp>
#include <spsph/solver/Rk4.hpp>
#include <spsph/solver/SphSettings.hpp>
#include <spsph/solver/VerletSkin.hpp>

#include <cmath>
#include <string>

namespace spsph {

/// A hydrostatic start: p_w = rho_w0 |g| (H - z) below the free surface z = H, zero above it,
/// where z = -x . g / |g| is the height against gravity (any direction of g, e.g. a tilted flume).
template <int Dim>
struct HydrostaticStart {
  bool enabled = false;
  Vec<Dim> gravity{};
  Real surface_height = 0;  // H [m], measured along -g / |g|

  /// The height z of x against gravity.
  Real height(const Real (&x)[Dim]) const {
    Real g2 = 0, gx = 0;
    for (int d = 0; d < Dim; ++d) g2 += gravity[d] * gravity[d], gx += gravity[d] * x[d];
    return g2 > 0 ? -gx / std::sqrt(g2) : Real(0);
  }
  /// The intrinsic density at x: rho_w0 without a hydrostatic start, else EOS^-1(p_w(x)).
  Real density(const TaitWater& water, const Real (&x)[Dim]) const {
    if (!enabled) return water.reference_density;
    Real g2 = 0;
    for (int d = 0; d < Dim; ++d) g2 += gravity[d] * gravity[d];
    const Real depth = surface_height - height(x);
    return depth > 0 ? water.density_at(water.reference_density * std::sqrt(g2) * depth) : water.reference_density;
  }
};

/// The options of a water phase on top of the shared SphSettings (whose av_sound_speed, when 0,
/// means the water's c0, L2802).
template <int Dim>
struct WaterSettings : SphSettings<Dim> {
  TaitWater water{};
  /// delta of the density diffusion (kernels/WaterRates.hpp); 0: none, as in the thesis.
  Real density_diffusion = 0;
  /// Also sets the dummy nodes' initial density (the thesis does not say how it set them, L2847).
  HydrostaticStart<Dim> hydrostatic{};
};

template <int Dim, class Kernel, class ExecSpace = DefaultExecSpace>
class WaterPhase : public PhaseOutput<Dim, typename ExecSpace::memory_space> {
 public:
  using memory_space = typename ExecSpace::memory_space;
  using Vector = VectorField<Dim, memory_space>;
  using Scalar = ScalarField<memory_space>;
  using Stress = ComponentField<StressLayout<Dim>::count, memory_space>;
  using Fields = ParticleFieldViews<Dim, memory_space>;

  /// `nodes` carry position, velocity, mass m = phi_w0 rho_w0 V0 and the initial intrinsic density.
  WaterPhase(NodeSet<Dim, memory_space> nodes, const Kernel& kernel, const WaterSettings<Dim>& settings)
      : nodes_(nodes),
        kernel_(kernel),
        settings_(settings),
        skin_(kernel.support_radius(), settings.neighbour_skin, settings.update_positions) {
    settings_.water.validate();
    const std::size_t n = nodes.size();
    velocity_ = rk4::Field<Vector>(nodes_.velocity, "water.rk4.velocity");
    density_ = rk4::Field<Scalar>(nodes_.density, "water.rk4.density");
    pressure_ = Scalar("water.pressure", n);
    water_fraction_ = Scalar("water.water_fraction", n);
    Kokkos::deep_copy(water_fraction_, Real(1));
    stress_ = Stress("water.stress", n);
    u_old_ = Vector("water.u_old", n);
    displacement_ = Vector("water.displacement", n);
    displacement_scratch_ = Vector("water.displacement_scratch", n);
    refresh_neighbours(true);
  }

  /// Rigid walls of dummy nodes, before the first step; the dummies start at rho_w0, or
  /// hydrostatic with settings.hydrostatic.
  void attach_walls(const DummyWalls<Dim, memory_space>& walls) {
    walls_ = walls;
    if (!walls_.active()) return;
    const auto& dummies = walls_.dummies();
    const std::size_t nd = dummies.size();
    dummy_density_state_ = Scalar("water.dummy_density", nd);
    auto host = Kokkos::create_mirror_view(dummy_density_state_);
    const auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), dummies.position);
    for (std::size_t b = 0; b < nd; ++b) {
      Real p[Dim];
      for (int d = 0; d < Dim; ++d) p[d] = x(b, d);
      host(b) = settings_.hydrostatic.density(settings_.water, p);
    }
    Kokkos::deep_copy(dummy_density_state_, host);
    dummy_density_ = rk4::Field<Scalar>(dummy_density_state_, "water.rk4.dummy_density");
    wall_sources_.active = true;
    wall_sources_.mass = Scalar("water.dummy_mass", nd);
    walls_changed();
    wall_sources_.pressure = Scalar("water.dummy_pressure", nd);
    refresh_walls(true);
  }

  /// The dummies' volume V_B = m_B / rho_B of the walls' set-up, filled with water of rho_w0 (the
  /// walls may have been built for a soil phase of another density); zero for removed walls.
  void walls_changed() {
    if (!wall_sources_.active) return;
    const auto& dummies = walls_.dummies();
    const auto mass = wall_sources_.mass, m = dummies.mass, rho = dummies.density;
    const Real rho0 = settings_.water.reference_density;
    Kokkos::parallel_for(
        "spsph::water_dummy_mass", Kokkos::RangePolicy<ExecSpace>(exec_, 0, dummies.size()),
        KOKKOS_LAMBDA(const int b) { mass(b) = m(b) / rho(b) * rho0; });
    exec_.fence();
  }

  // ---- the RK4 step, driven by PhaseSimulation ----
  void begin_step() {
    velocity_.begin(exec_);
    density_.begin(exec_);
    if (wall_sources_.active) dummy_density_.begin(exec_);
    Kokkos::deep_copy(exec_, u_old_, nodes_.velocity);
  }

  void evaluate_rates(Real t) {
    const auto water = stage_particles();
    compute_water_pressure(exec_, settings_.water, water.density, water.pressure);
    if (wall_sources_.active) {
      wall_sources_.density = dummy_density_.stage;
      compute_water_pressure(exec_, settings_.water, wall_sources_.density, wall_sources_.pressure);
      compute_dummy_density_rate(exec_, dummy_list_, dummy_pairs_, water, dummy_density_.stage, dummy_density_.rate);
    }
    compute_water_rates(exec_, list_, pairs_, water, wall_sources_, momentum_parameters(t), source_rows_,
                        velocity_.rate, density_.rate);
  }

  void advance_stage(const rk4::Stage& s, Real /*t*/) {
    velocity_.accumulate(exec_, s);
    density_.accumulate(exec_, s);
    if (wall_sources_.active) {
      dummy_density_.accumulate(exec_, s);
      clamp_dummy_density(exec_, dummy_density_.produced(s), settings_.water.reference_density);
    }
  }

  void end_step(Real dt, long /*step*/) {
    update_positions(exec_, list_, pairs_.w, nodes_.position, nodes_.velocity, u_old_, nodes_.mass, nodes_.density,
                     kernel_, dt, settings_.xsph_epsilon, settings_.update_positions, displacement_,
                     displacement_scratch_, xsph_volumes_);
    if (settings_.update_positions) refresh_neighbours(false);
  }

  /// Checkpoints: nodes, displacement, dummy densities, the skin's build positions and counters.
  void archive_state(StateArchive& archive, const std::string& prefix) {
    spsph::archive_state(archive, prefix + "nodes/", nodes_);
    archive_view(archive, prefix + "nodes/displacement", displacement_);
    archive_view(archive, prefix + "nodes/water_fraction", water_fraction_);
    if (wall_sources_.active) archive_view(archive, prefix + "dummy_nodes/density", dummy_density_state_);
    skin_.archive_state(archive, prefix + "verlet_skin/");
    long builds = list_builds_;
    archive_value(archive, prefix + "neighbour_list_builds", builds);
    if (!archive.restoring()) return;
    skin_.rebuild_as_recorded(
        exec_, [&](bool force) { refresh_neighbours(force); }, nodes_.position);
    list_builds_ = builds;
    exec_.fence();
  }

  /// The nodes' stage state for a coupling (PhaseStage.hpp); the density is the intrinsic rho_w,
  /// and pressure() holds p_w of the stage once evaluate_rates ran.
  PhaseStage<Dim, memory_space> stage() const {
    return {nodes_.position, velocity_.stage, nodes_.mass, density_.stage, velocity_.rate};
  }

  // ---- state ----
  const NodeSet<Dim, memory_space>& nodes() const { return nodes_; }
  const TaitWater& water() const { return settings_.water; }
  const WaterSettings<Dim>& settings() const { return settings_; }
  /// p_w of the nodes at the end of the last step (after refresh_for_output) or of the last stage.
  const Scalar& pressure() const { return pressure_; }
  /// phi_w at the water nodes (1 unless a coupling with soil sets it).
  const Scalar& water_fraction() const { return water_fraction_; }
  /// The dummy nodes' density (empty without walls).
  const Scalar& dummy_density() const { return dummy_density_state_; }
  const Vector& displacement() const { return displacement_; }
  const NeighbourList<memory_space>& neighbours() const { return list_; }
  long neighbour_list_builds() const override { return list_builds_; }
  /// The RK4 velocity field (a coupling adds the drag to its rate).
  const rk4::Field<Vector>& velocity_field() const { return velocity_; }
  Real sound_speed() const override { return settings_.water.sound_speed; }

  // ---- PhaseOutput ----
  /// Pressure and the stress -p_w I (8.21) of the end-of-step density.
  void refresh_for_output() override {
    compute_water_pressure(exec_, settings_.water, nodes_.density, pressure_);
    const auto p = pressure_;
    const auto stress = stress_;
    Kokkos::parallel_for(
        "spsph::water_stress", Kokkos::RangePolicy<ExecSpace>(exec_, 0, nodes_.size()), KOKKOS_LAMBDA(const int a) {
          using L = StressLayout<Dim>;
          for (int c = 0; c < L::count; ++c) stress(a, c) = 0;
          stress(a, L::xx) = stress(a, L::yy) = stress(a, L::zz) = -p(a);  // all three normal components
        });
    exec_.fence();
  }
  Fields node_fields() const override {
    Fields f;
    f.position = nodes_.position, f.velocity = nodes_.velocity, f.displacement = displacement_;
    f.stress = stress_, f.mass = nodes_.mass, f.density = nodes_.density, f.pressure = pressure_;
    return f;
  }
  Fields stress_point_fields() const override { return {}; }
  Fields stress_carrier() const override { return node_fields(); }

 private:
  WaterParticles<Dim, memory_space> stage_particles() const {
    WaterParticles<Dim, memory_space> w;
    w.velocity = velocity_.stage, w.mass = nodes_.mass, w.density = density_.stage, w.pressure = pressure_;
    w.water_fraction = water_fraction_;
    return w;
  }

  WaterMomentumParameters<Dim> momentum_parameters(Real t) const {
    const auto common = stage_momentum_parameters<Dim>(settings_, settings_.water.sound_speed, t);
    WaterMomentumParameters<Dim> p;
    p.av_alpha = common.av_alpha, p.av_beta = common.av_beta, p.sound_speed = common.sound_speed;
    p.smoothing_length = common.smoothing_length, p.body_force = common.body_force;
    p.density_diffusion = settings_.density_diffusion, p.water = settings_.water;
    return p;
  }

  void refresh_neighbours(bool force) {
    const bool rebuild = skin_.expired(exec_, force, nodes_.position);
    if (rebuild) {
      grid_ = build_cell_grid(exec_, nodes_.position, skin_.radius());
      update_neighbour_list(exec_, list_, nodes_.position, grid_, skin_.radius(), SelfPairs::Include);
      skin_.record(exec_, nodes_.position);
      ++list_builds_;
    }
    update_pair_kernel_cache(exec_, list_, nodes_.position, nodes_.position, kernel_, pairs_,
                             settings_.xsph_epsilon > 0);  // W for XSPH's next move
    refresh_walls(rebuild);
  }

  /// The water -> dummy pairs (through the walls' grid) and the dummy -> water pairs (through the
  /// water's grid, rebuilt with the water list).
  void refresh_walls(bool rebuild) {
    if (!wall_sources_.active) return;
    walls_.refresh(exec_, wall_pairs_, nodes_.position, kernel_, skin_.radius(), rebuild);
    wall_sources_.list = wall_pairs_.list;
    wall_sources_.pairs = wall_pairs_.pairs;
    const auto& dummies = walls_.dummies();
    if (rebuild || dummy_list_.num_targets() != dummies.size())
      update_neighbour_list(exec_, dummy_list_, dummies.position, grid_, skin_.radius(), SelfPairs::Include);
    update_pair_kernel_cache(exec_, dummy_list_, dummies.position, nodes_.position, kernel_, dummy_pairs_);
  }

  ExecSpace exec_;
  NodeSet<Dim, memory_space> nodes_;
  Kernel kernel_;
  WaterSettings<Dim> settings_;
  VerletSkin<Dim, memory_space> skin_;
  CellGrid<Dim, memory_space> grid_;  // the water nodes at the last list build
  NeighbourList<memory_space> list_;
  PairKernelCache<Dim, memory_space> pairs_;
  long list_builds_ = 0;
  rk4::Field<Vector> velocity_;
  rk4::Field<Scalar> density_;
  Scalar pressure_, water_fraction_;
  WaterSourceRows<Dim, memory_space> source_rows_;  // scratch of compute_water_rates
  Stress stress_;                                   // -p_w I, for output
  Vector u_old_, displacement_, displacement_scratch_;
  ParticleVolumes<memory_space> xsph_volumes_;  // V = m / rho of the nodes, for XSPH
  // Walls
  DummyWalls<Dim, memory_space> walls_;
  DummyWallPairs<Dim, memory_space> wall_pairs_;  // water node -> dummy (list, kernel data)
  WaterWallSources<Dim, memory_space> wall_sources_;
  NeighbourList<memory_space> dummy_list_;          // dummy -> water nodes
  PairKernelCache<Dim, memory_space> dummy_pairs_;  // grad_B W_Ba of dummy_list_
  Scalar dummy_density_state_;
  rk4::Field<Scalar> dummy_density_;
};

}  // namespace spsph
