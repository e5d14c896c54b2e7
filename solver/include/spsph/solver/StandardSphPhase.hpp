#pragma once
// A Standard (collocated) SPH phase for soils: velocity and stress on the same nodes, Eqs.
// (4.47)-(4.50). The simulation (PhaseSimulation.hpp) drives its RK4 stages (4.107)-(4.112) and
// the once-per-step move (4.113)-(4.115).
//
// Per RK4 stage (Section 4.6 order): velocity gradient and acceleration (stress divergence, AV,
// artificial stress, boundary terms, body force, damping) in one pass over the pairs, which also
// turns each node's gradient into its stress rate (Jaumann + material) and density rate ->
// repulsive force -> stage update -> constraints and stress return on the state it produced.
// Pair kernel data and CSPM matrices are refreshed once per step (positions change only between
// steps).

#include <spsph/core/NodeSet.hpp>
#include <spsph/core/StressLayout.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/ArtificialStress.hpp>
#include <spsph/kernels/CspmCorrection.hpp>
#include <spsph/kernels/FreeSurface.hpp>
#include <spsph/kernels/MomentumRate.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/NodeConstraints.hpp>
#include <spsph/kernels/ParticleShifting.hpp>
#include <spsph/kernels/PositionUpdate.hpp>
#include <spsph/kernels/StagePairCache.hpp>
#include <spsph/kernels/StandardSphRates.hpp>
#include <spsph/kernels/StressRate.hpp>
#include <spsph/kernels/VelocityGradient.hpp>
#include <spsph/solver/DummyWalls.hpp>
#include <spsph/solver/PhaseOutput.hpp>
#include <spsph/solver/PhaseStage.hpp>
#include <spsph/solver/Rk4.hpp>
#include <spsph/solver/SphSettings.hpp>
#include <spsph/solver/StandardSphSettings.hpp>
#include <spsph/solver/VerletSkin.hpp>

#include <stdexcept>
#include <string>
#include <type_traits>

namespace spsph {

template <int Dim, class Material, class Kernel, class ExecSpace = DefaultExecSpace>
class StandardSphPhase : public PhaseOutput<Dim, typename ExecSpace::memory_space> {
 public:
  using memory_space = typename ExecSpace::memory_space;
  static constexpr int stress_components = StressLayout<Dim>::count;
  using Stress = ComponentField<stress_components, memory_space>;
  using Vector = VectorField<Dim, memory_space>;
  using Scalar = ScalarField<memory_space>;
  using Fields = ParticleFieldViews<Dim, memory_space>;
  /// The per-step pair data of the stage loop (StagePairCache.hpp: 8 targets' pairs side by side
  /// where this build runs the loop 8 or 4 targets at a time, else in the list's own order).
  using PairCache = StagePairCache<ExecSpace, Dim>;

  StandardSphPhase(NodeSet<Dim, memory_space> nodes, const Material& material, const Kernel& kernel,
                   const StandardSphSettings<Dim>& settings, NodeConstraints<Dim, memory_space> constraints)
      : nodes_(nodes),
        material_(material),
        kernel_(kernel),
        settings_(settings),
        constraints_(constraints),
        skin_(kernel.support_radius(), settings.neighbour_skin, settings.update_positions) {
    const std::size_t n = nodes.size();
    stress_ = Stress("nodes.stress", n);
    plastic_strain_ = Scalar("nodes.plastic_strain", n);
    velocity_ = rk4::Field<Vector>(nodes_.velocity, "rk4.velocity");
    stress_rk_ = rk4::Field<Stress>(stress_, "rk4.stress");
    plastic_rk_ = rk4::Field<Scalar>(plastic_strain_, "rk4.plastic_strain");
    density_rk_ = rk4::Field<Scalar>(nodes_.density, "rk4.density");
    u_old_ = Vector("nodes.u_old", n);
    displacement_scratch_ = Vector("nodes.displacement_scratch", n);
    displacement_ = Vector("nodes.displacement", n);
    // One material of uniform initial density: c from rho_0 of the first node.
    if (n > 0) {
      auto rho0 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(nodes_.density, 0));
      sound_speed_ = material_.sound_speed(rho0());
    }
    if (settings.artificial_stress_epsilon > 0 && !(settings.lattice_spacing > 0))
      throw std::invalid_argument("StandardSphPhase: artificial stress needs lattice_spacing > 0");
    if (settings.cspm) cspm_ = TensorField<Dim, memory_space>("nodes.cspm_inverse", n);
    apply_node_constraints(exec_, constraints_, nodes_.velocity, stress_, Real(0));
    refresh_neighbours(true);
  }

  /// Sets the initial stress (e.g. a geostatic state) before the first step.
  void set_stress(const Stress& s) {
    Kokkos::deep_copy(stress_, s);
    apply_node_constraints(exec_, constraints_, nodes_.velocity, stress_, Real(0));
  }

  /// Rigid walls of dummy nodes (Section 4.4), before the first step.
  void attach_walls(const DummyWalls<Dim, memory_space>& walls) {
    if (walls.active() && settings_.cspm)
      throw std::invalid_argument("StandardSphPhase: dummy-node walls are not combined with CSPM");
    walls_ = walls;
    refresh_walls(true);
  }

  // ---- the RK4 step, driven by PhaseSimulation ----
  void begin_step() {
    velocity_.begin(exec_);
    stress_rk_.begin(exec_);
    plastic_rk_.begin(exec_);
    density_rk_.begin(exec_);
    Kokkos::deep_copy(exec_, u_old_, nodes_.velocity);
  }

  /// Rates of the stage state at time t.
  void evaluate_rates(Real t) {
    const Scalar density = settings_.continuity_density ? density_rk_.stage : nodes_.density;
    MomentumParameters<Dim> params = stage_momentum_parameters<Dim>(settings_, sound_speed_, t);
    params.cspm = settings_.cspm;
    const Real epsilon = Dim <= 2 ? settings_.artificial_stress_epsilon : Real(0);
    pack_standard_sph_sources(exec_, moving_particles(velocity_.stage, nodes_.mass, density), stress_rk_.stage,
                              params.cspm, epsilon, sources_);
    const auto rates = node_rates(velocity_.rate);  // the gradient stays in the loop
    // The stress rate (Jaumann + material) and the density rate of each node come out of the same
    // pass, from the velocity gradient it has just summed (bench/README: "Fewer passes per stage").
    const auto stress_rates =
        particle_stress_rates<memory_space, Dim>(stress_rk_.stage, plastic_rk_.stage, density, material_, t,
                                                 stress_rk_.rate, plastic_rk_.rate, density_rk_.rate);
    if (settings_.cache_pair_gradients)
      compute_rates(pairs_, params, rates, epsilon, stress_rates);
    else
      compute_rates(KernelPairGradients<Dim, memory_space, Kernel>(nodes_.position, nodes_.position, kernel_), params,
                    rates, epsilon, stress_rates);
    walls_.add_repulsion(exec_, repulsion_pairs_, nodes_.position, velocity_.rate);
  }

  /// Stage update, then constraints and the stress return on the state it produced (at time t).
  /// Each is per node, so one kernel does all three for a node in turn: the same operations in the
  /// same order as separate passes (bitwise), with one launch per stage instead of five or six.
  void advance_stage(const rk4::Stage& s, Real t) {
    const rk4::StageUpdate update = s.update();
    const auto velocity = velocity_;
    const auto stress = stress_rk_;
    const auto plastic = plastic_rk_, density = density_rk_;
    const bool continuity = settings_.continuity_density;
    const auto constraints = constraints_;
    const auto velocity_out = velocity_.produced(s);
    const auto stress_out = stress_rk_.produced(s);
    const auto plastic_out = plastic_rk_.produced(s);
    const int ncomp = stress_components;
    const Material material = material_;
    Kokkos::parallel_for(
        "spsph::standard_sph_stage_update", Kokkos::RangePolicy<ExecSpace>(exec_, 0, nodes_.size()),
        KOKKOS_LAMBDA(const int i) {
          velocity.accumulate_element(i, update);
          stress.accumulate_element(i, update);
          plastic.accumulate_element(i, update);
          if (continuity) density.accumulate_element(i, update);
          if (constraints.any) constrain_node(constraints, velocity_out, stress_out, i, ncomp, t);
          return_stress_to_yield_surface<Dim>(material, stress_out, plastic_out, i, t);
        });
  }

  /// The once-per-step move (Eqs. (4.113)-(4.115)), the list refresh, and particle shifting.
  void end_step(Real dt, long /*step*/) {
    update_positions(exec_, list_, pairs_.w, nodes_.position, nodes_.velocity, u_old_, nodes_.mass, nodes_.density,
                     kernel_, dt, settings_.xsph_epsilon, settings_.update_positions, displacement_,
                     displacement_scratch_, xsph_volumes_);
    if (settings_.update_positions) refresh_neighbours(false);
    if (settings_.particle_shifting) shift_and_refresh(dt);
  }

  /// Checkpoints (io/StateArchive.hpp): what carries over from one step to the next. Restoring
  /// into a phase set up from the same case then rebuilds what derives from it: the lists from the
  /// positions of their last build, the pair data from the current positions.
  void archive_state(StateArchive& archive, const std::string& prefix) {
    spsph::archive_state(archive, prefix + "nodes/", nodes_);
    archive_view(archive, prefix + "nodes/stress", stress_);
    archive_view(archive, prefix + "nodes/plastic_strain", plastic_strain_);
    archive_view(archive, prefix + "nodes/displacement", displacement_);
    skin_.archive_state(archive, prefix + "verlet_skin/");
    long builds = list_builds_;
    archive_value(archive, prefix + "neighbour_list_builds", builds);
    archive_value(archive, prefix + "free_surface_nodes", surface_nodes_);
    if (!archive.restoring()) return;
    skin_.rebuild_as_recorded(
        exec_, [&](bool force) { refresh_neighbours(force); }, nodes_.position);
    list_builds_ = builds;
    exec_.fence();
  }

  /// The nodes' stage state for a coupling (PhaseStage.hpp).
  PhaseStage<Dim, memory_space> stage() const {
    return {nodes_.position, velocity_.stage, nodes_.mass,
            settings_.continuity_density ? density_rk_.stage : nodes_.density, velocity_.rate};
  }

  // ---- state ----
  const NodeSet<Dim, memory_space>& nodes() const { return nodes_; }
  const Stress& stress() const { return stress_; }
  const Scalar& plastic_strain() const { return plastic_strain_; }
  /// Displacement since t = 0, accumulated also when positions are not updated.
  const Vector& displacement() const { return displacement_; }
  const NeighbourList<memory_space>& neighbours() const { return list_; }
  /// How often the neighbour list was rebuilt (once at construction, then when the skin ran out).
  long neighbour_list_builds() const override { return list_builds_; }
  const StandardSphSettings<Dim>& settings() const { return settings_; }
  /// Particle shifting: nodes found on the free surface at the last step.
  long free_surface_nodes() const { return surface_nodes_; }
  Real sound_speed() const override { return sound_speed_; }

  // ---- PhaseOutput ----
  void refresh_for_output() override {}
  Fields node_fields() const override {
    Fields f;
    f.position = nodes_.position, f.velocity = nodes_.velocity, f.displacement = displacement_;
    f.stress = stress_, f.plastic_strain = plastic_strain_, f.mass = nodes_.mass, f.density = nodes_.density;
    return f;
  }
  Fields stress_point_fields() const override { return {}; }
  Fields stress_carrier() const override { return node_fields(); }

 private:
  /// The stage loop on pair gradients from `pairs` (the cache, or evaluated in place).
  template <class Pairs, class StressRates>
  void compute_rates(const Pairs& pairs, const MomentumParameters<Dim>& params,
                     const NodeRates<Dim, memory_space>& rates, Real epsilon, const StressRates& stress_rates) {
    if (epsilon > 0)  // with the artificial stress pair term of Eq. (4.82), in the same pass
      compute_standard_sph_rates(
          exec_, list_, pairs, sources_, stress_rk_.stage, params, cspm_, rates, node_walls_,
          make_artificial_stress_pairs<Dim>(kernel_, settings_.artificial_stress_exponent, settings_.lattice_spacing),
          stress_rates);
    else
      compute_standard_sph_rates(exec_, list_, pairs, sources_, stress_rk_.stage, params, cspm_, rates, node_walls_,
                                 NoArtificialStressPairs{}, stress_rates);
  }

  /// After the positions moved: rebuild the list if the skin is used up (or `force`), then refresh
  /// everything that depends on the positions (pair kernel data, CSPM matrices).
  void refresh_neighbours(bool force) {
    const bool rebuild = skin_.expired(exec_, force, nodes_.position);
    if (rebuild) {
      const auto grid = build_cell_grid(exec_, nodes_.position, skin_.radius());
      update_neighbour_list(exec_, list_, nodes_.position, grid, skin_.radius(), SelfPairs::Include);
      skin_.record(exec_, nodes_.position);
      ++list_builds_;
    }
    refresh_walls(rebuild);
    if (settings_.cache_pair_gradients)
      update_pair_kernel_cache(exec_, list_, nodes_.position, nodes_.position, kernel_, pairs_, pair_values_needed());
    if (settings_.cspm)
      compute_cspm_correction(exec_, list_, nodes_.position, nodes_.position, nodes_.mass, nodes_.density, kernel_,
                              cspm_);
  }

  /// Particle shifting on the end-of-step state (positions, velocity, stress, plastic strain by
  /// first-order Taylor expansion), then the geometry refresh for the shifted positions.
  void shift_and_refresh(Real dt) {
    if constexpr (Dim == 2) {
      const std::size_t n = nodes_.size();
      if (surface_.extent(0) != n) {
        surface_ = FlagField<memory_space>("nodes.free_surface", n);
        lambda_ = Scalar("nodes.free_surface_lambda", n);
        normal_ = Vector("nodes.free_surface_normal", n);
        shift_scratch_.resize(n);
      }
      const auto dummies = walls_.dummy_sources(node_walls_);
      surface_nodes_ = static_cast<long>(detect_free_surface(exec_, list_, nodes_.position, nodes_.mass, nodes_.density,
                                                             dummies, kernel_, surface_, lambda_, normal_));
      shift_particles(exec_, list_, nodes_.position, nodes_.velocity, stress_, nodes_.mass, nodes_.density, dummies,
                      surface_, normal_, kernel_, dt, settings_.shifting, shift_scratch_, plastic_strain_);
      add_vector_field(exec_, shift_scratch_.shift, displacement_);
      refresh_neighbours(false);
    } else {
      (void)dt;
      throw std::invalid_argument("StandardSphPhase: particle shifting is implemented in 2D only");
    }
  }

  /// W_ij in the pair cache: for XSPH's next move, and for the artificial stress's f_ij where the
  /// stage loop reads it from the sliced cache (the scalar loop evaluates it per tensile pair).
  bool pair_values_needed() const {
    constexpr bool sliced = is_sliced_pair_cache<PairCache>;
    return settings_.xsph_epsilon > 0 || (sliced && Dim <= 2 && settings_.artificial_stress_epsilon > 0);
  }

  void refresh_walls(bool rebuild) {
    walls_.refresh_node_pairs(exec_, node_walls_, repulsion_pairs_, nodes_.position, kernel_, skin_.radius(), rebuild);
  }

  ExecSpace exec_;
  NodeSet<Dim, memory_space> nodes_;
  Material material_;
  Kernel kernel_;
  StandardSphSettings<Dim> settings_;
  NodeConstraints<Dim, memory_space> constraints_;
  VerletSkin<Dim, memory_space> skin_;
  NeighbourList<memory_space> list_;
  PairCache pairs_;                                // x_ij, grad W_ij of list_, refreshed every step
  StandardSphSources<Dim, memory_space> sources_;  // the stage state packed per node, once per stage
  DummyWalls<Dim, memory_space> walls_;
  NeighbourList<memory_space> repulsion_pairs_;   // node -> repulsive boundary particles
  DummyWallPairs<Dim, memory_space> node_walls_;  // node -> dummy pairs (inactive without walls)
  long list_builds_ = 0;
  Stress stress_;
  Scalar plastic_strain_;
  Real sound_speed_ = 0;
  rk4::Field<Vector> velocity_;
  rk4::Field<Stress> stress_rk_;
  rk4::Field<Scalar> plastic_rk_, density_rk_;
  Vector u_old_, displacement_, displacement_scratch_;
  ParticleVolumes<memory_space> xsph_volumes_;  // V = m / rho of the nodes, for XSPH
  TensorField<Dim, memory_space> cspm_;         // empty unless settings.cspm
  FlagField<memory_space> surface_;             // particle shifting: free-surface flags, lambda, normals
  Scalar lambda_;
  Vector normal_;
  ParticleShiftingScratch<Dim, memory_space> shift_scratch_;
  long surface_nodes_ = 0;
};

}  // namespace spsph
