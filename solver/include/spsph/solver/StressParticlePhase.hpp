#pragma once
// A Stress-Particle SPH phase (Sections 4.8-4.9): velocity on the nodes, stress on a second set of
// stress-points. The simulation (PhaseSimulation.hpp) drives its RK4 stages. Per RK4 stage
// (Section 4.6 order):
//   1. velocity node -> stress-point and stress stress-point -> node (Average, SPH-CSPM/Shepard or
//      linear MLS interpolation, Eqs. (4.123)-(4.137), or the owner average of Dyka's 1D scheme);
//   2. node boundary conditions on the interpolated node stress (zero traction, symmetry);
//   3. stress divergence on the nodes (4.152) with AV between nodes, body force, damping;
//   4. velocity gradient on the stress-points (4.153), then Jaumann + material rate there;
//   5. stage update of u (nodes) and sigma, eps_p (stress-points); velocity constraints, zero velocity on
//      isolated nodes, and the stress return on the new stage state.
// Optional CSPM (Eqs. (4.79)-(4.81)) corrects the stress divergence on the nodes (from their
// stress-point neighbours) and/or the velocity gradient on the stress-points (from their node
// neighbours). The thesis corrects both (Section 5.3); measured here, correcting both makes the
// corner of a free top face and a symmetry face unstable for SP2/SP3 under plastic flow (the
// viscoplastic slope, TestStressParticleSlopes), while either one alone is stable.
//
// Positions change once per step, after RK4 (or never: the small-displacement cases of Chapter 5).
// Neighbour lists (with a Verlet skin), CSPM matrices, transfer weights and kernel gradients are
// refreshed once per step (InterpolationWeights.hpp; both transfer lists in one pass, as they hold
// the same pairs, TransposedPairs.hpp) and shared by the four stages, each of which is two fused loops, one over the
// nodes and one over the stress-points (StressParticleStage.hpp). The lists have two skins: the node
// lists (node -> node, node -> dummy) expire with the nodes' motion alone, the transfer lists
// (node -> stress-point, its transpose, stress-point -> dummy) with the nodes' or the stress-points'.
// The velocity-vector motion re-aims stress-points nearly every step while the block flows, which
// with one skin for all rebuilt every list almost every step (bench/README.md).
//
// Motion (Sections 4.9, 6.0): nodes by Eq. (4.113), x += dt (u^n + u^{n+1}) / 2, or XSPH (4.115);
// stress-points either follow their node at a fixed offset (outside approach, algorithm (A) of
// Section 6.0, the Chapter 6 default) or move with their interpolated velocity by Eq. (4.113)
// (algorithm (D), the inside approach's update; with XSPH, by the nodes' XSPH moves interpolated). With positions
// fixed, node displacements are still integrated by Eq. (4.113) for output.
//
// Density: constant, or (settings.continuity_density) evolved on the nodes by continuity over their
// node neighbours, with the stress-points' density following their nodes' at every stage
// (StressParticleDensity.hpp). In a two-phase soil that is the evolving phi_s of Eq. (8.34).

#include <spsph/core/NodeSet.hpp>
#include <spsph/core/StressPointSet.hpp>
#include <spsph/kernels/CspmCorrection.hpp>
#include <spsph/kernels/InterpolationMethod.hpp>
#include <spsph/kernels/InterpolationWeights.hpp>
#include <spsph/kernels/IsolatedNodes.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/NodeConstraints.hpp>
#include <spsph/kernels/PositionUpdate.hpp>
#include <spsph/kernels/StagePairCache.hpp>
#include <spsph/kernels/StressParticleDensity.hpp>
#include <spsph/kernels/StressParticleStage.hpp>
#include <spsph/kernels/StressPointAdaptation.hpp>
#include <spsph/kernels/StressPointMotion.hpp>
#include <spsph/kernels/StressRate.hpp>
#include <spsph/kernels/VelocityGradient.hpp>
#include <spsph/solver/DummyWalls.hpp>
#include <spsph/solver/PhaseOutput.hpp>
#include <spsph/solver/PhaseStage.hpp>
#include <spsph/solver/Rk4.hpp>
#include <spsph/solver/SphSettings.hpp>
#include <spsph/solver/StressParticleSettings.hpp>
#include <spsph/solver/VerletSkin.hpp>

#include <stdexcept>
#include <string>

namespace spsph {

template <int Dim, class Material, class Kernel, class ExecSpace = DefaultExecSpace>
class StressParticlePhase : public PhaseOutput<Dim, typename ExecSpace::memory_space> {
 public:
  using memory_space = typename ExecSpace::memory_space;
  using Stress = ComponentField<StressLayout<Dim>::count, memory_space>;
  using Vector = VectorField<Dim, memory_space>;
  using Scalar = ScalarField<memory_space>;
  using Fields = ParticleFieldViews<Dim, memory_space>;

  StressParticlePhase(NodeSet<Dim, memory_space> nodes, StressPointSet<Dim, memory_space> points,
                      const Material& material, const Kernel& kernel, const StressParticleSettings<Dim>& settings,
                      NodeConstraints<Dim, memory_space> constraints)
      : nodes_(nodes),
        points_(points),
        material_(material),
        kernel_(kernel),
        settings_(settings),
        constraints_(constraints),
        node_skin_(kernel.support_radius(), settings.neighbour_skin, settings.update_positions),
        transfer_skin_(node_skin_) {
    check_settings();
    const std::size_t n = nodes.size(), m = points.size();
    node_stress_ = Stress("nodes.interpolated_stress", n);
    node_plastic_strain_ = Scalar("nodes.interpolated_plastic_strain", n);
    displacement_ = Vector("nodes.displacement", n);
    u_old_ = Vector("rk4.u_old", n);
    velocity_ = rk4::Field<Vector>(nodes_.velocity, "rk4.velocity");
    stress_ = rk4::Field<Stress>(points_.stress, "rk4.stress");
    plastic_ = rk4::Field<Scalar>(points_.plastic_strain, "rk4.plastic_strain");
    if (settings_.continuity_density) {
      density_ = rk4::Field<Scalar>(nodes_.density, "rk4.density");
      point_stage_density_ = Scalar("stress_points.stage_density", m);
    }
    displacement_scratch_ = Vector("nodes.displacement_scratch", n);
    allocate_motion_state();
    refresh_geometry(true);
    if (settings_.point_motion == StressPointMotion::ConcentrationCriterion)
      stress_point_concentration(exec_, node_to_points_, nodes_.position, points_.position, points_.mass,
                                 points_.density, kernel_, initial_concentration_);
    if (m > 0) {
      auto rho0 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(points_.density, 0));
      sound_speed_ = material_.sound_speed(rho0());
    }
    apply_node_constraints(exec_, constraints_, nodes_.velocity, node_stress_, Real(0));
    refresh_interpolated_fields();
  }

  /// Rigid walls of dummy nodes (Sections 4.4, 4.8.6), before the first step.
  void attach_walls(const DummyWalls<Dim, memory_space>& walls) {
    if (walls.active() && (settings_.cspm_divergence || settings_.cspm_velocity_gradient))
      throw std::invalid_argument("StressParticlePhase: dummy-node walls are not combined with CSPM");
    walls_ = walls;
    refresh_node_wall_pairs(true);
    refresh_stress_point_wall_pairs(true);
  }

  /// The nodes' stage state for a coupling (PhaseStage.hpp).
  PhaseStage<Dim, memory_space> stage() const {
    return {nodes_.position, velocity_.stage, nodes_.mass, node_stage_density(), velocity_.rate};
  }

  // ---- the RK4 step, driven by PhaseSimulation ----
  void begin_step() {
    Kokkos::deep_copy(exec_, u_old_, nodes_.velocity);
    velocity_.begin(exec_);
    stress_.begin(exec_);
    plastic_.begin(exec_);
    if (settings_.continuity_density) {
      density_.begin(exec_);
      Kokkos::deep_copy(exec_, point_stage_density_, points_.density);
    } else {  // masses and densities stay as they are for the whole step
      update_particle_volumes(exec_, points_.mass, points_.density, point_volumes_);
      update_particle_volumes(exec_, nodes_.mass, nodes_.density, node_volumes_);
    }
  }

  /// One stage's rates: the node loop (stress transfer, BCs, momentum) and the stress-point loop
  /// (velocity transfer, velocity gradient, constitutive rate).
  void evaluate_rates(Real t) {
    MomentumParameters<Dim> params = stage_momentum_parameters<Dim>(settings_, sound_speed_, t);
    params.cspm = settings_.cspm_divergence;
    const auto nodes = moving_particles(velocity_.stage, nodes_.mass, node_stage_density());
    Scalar point_density = points_.density;
    if (settings_.continuity_density) {
      stress_point_density_from_nodes(exec_, point_to_nodes_, point_pairs_.phi, points_.owner, density_.stage,
                                      point_stage_density_);
      node_continuity_density_rate(exec_, node_to_nodes_, node_node_pairs_, velocity_.stage, nodes_.mass,
                                   density_.stage, node_walls_, density_.rate);
      point_density = point_stage_density_;
      update_particle_volumes(exec_, points_.mass, point_density, point_volumes_);
      update_particle_volumes(exec_, nodes_.mass, density_.stage, node_volumes_);
    }
    stress_particle_node_stage(exec_, node_to_points_, node_pairs_, node_to_nodes_, node_node_pairs_, nodes,
                               stress_carriers(points_.mass, point_density, point_volumes_, stress_.stage),
                               constraints_, params, node_stress_, velocity_.rate, node_walls_);
    walls_.add_repulsion(exec_, repulsion_pairs_, nodes_.position, velocity_.rate);
    stress_particle_point_stage(exec_, point_to_nodes_, point_pairs_, nodes, node_volumes_.volume, stress_.stage,
                                plastic_.stage, material_, t, points_.velocity, stress_.rate, plastic_.rate,
                                point_walls_);
  }

  /// Stage update; velocity constraints, isolated nodes and the stress return on its state (at t).
  /// All per particle, so one kernel per particle set does them in turn: the nodes' update,
  /// constraints and isolated-node velocities, then the stress-points' update and return (the same
  /// operations in the same order as separate passes, with two launches per stage instead of six).
  void advance_stage(const rk4::Stage& s, Real t) {
    const rk4::StageUpdate update = s.update();
    const auto velocity = velocity_;
    const auto density = density_;
    const bool continuity = settings_.continuity_density;
    const auto constraints = constraints_;
    const auto velocity_out = velocity_.produced(s);
    const auto node_stress = node_stress_;
    const int ncomp = static_cast<int>(node_stress_.extent(1));
    const auto isolated = isolated_;
    const bool any_isolated = isolated_nodes_ > 0;
    Kokkos::parallel_for(
        "spsph::stress_particle_node_update", Kokkos::RangePolicy<ExecSpace>(exec_, 0, nodes_.size()),
        KOKKOS_LAMBDA(const int i) {
          velocity.accumulate_element(i, update);
          if (continuity) density.accumulate_element(i, update);
          if (constraints.any) constrain_node(constraints, velocity_out, node_stress, i, ncomp, t);
          if (any_isolated) zero_velocity_if_isolated(isolated, velocity_out, i);  // Section 5.5.1's remedy
        });
    const auto stress = stress_;
    const auto plastic = plastic_;
    const auto stress_out = stress_.produced(s);
    const auto plastic_out = plastic_.produced(s);
    const Material material = material_;
    Kokkos::parallel_for(
        "spsph::stress_point_update", Kokkos::RangePolicy<ExecSpace>(exec_, 0, stress_.state.extent(0)),
        KOKKOS_LAMBDA(const int j) {
          stress.accumulate_element(j, update);
          plastic.accumulate_element(j, update);
          return_stress_to_yield_surface<Dim>(material, stress_out, plastic_out, j, t);
        });
  }

  /// The once-per-step move of step number `step` (1 for the first), or, with positions fixed, the
  /// node displacements by Eq. (4.113) for output.
  void end_step(Real dt, long step) {
    // The stress-points' density of the new state, before the geometry refresh weighs with it.
    if (settings_.continuity_density)
      stress_point_density_from_nodes(exec_, point_to_nodes_, point_pairs_.phi, points_.owner, nodes_.density,
                                      points_.density);
    if (settings_.update_positions)
      move_particles(dt, step);
    else
      integrate_displacement(exec_, displacement_, u_old_, nodes_.velocity, dt);
  }

  /// Checkpoints (io/StateArchive.hpp): what carries over from one step to the next, including
  /// the motion rule's memory (offsets, the motion filter's reference positions and mobility).
  /// Restoring into a phase set up from the same case then rebuilds what derives from it: the lists
  /// from the positions of their last build, transfer weights and pair data from the current ones.
  void archive_state(StateArchive& archive, const std::string& prefix) {
    spsph::archive_state(archive, prefix + "nodes/", nodes_);
    spsph::archive_state(archive, prefix + "stress_points/", points_);
    archive_view(archive, prefix + "nodes/displacement", displacement_);
    archive_view(archive, prefix + "nodes/interpolated_stress", node_stress_);
    archive_view(archive, prefix + "nodes/interpolated_plastic_strain", node_plastic_strain_);
    const auto optional_view = [&](const std::string& name, const auto& view) {
      if (view.extent(0) > 0) archive_view(archive, prefix + name, view);
    };
    optional_view("stress_points/offset", point_offset_);
    optional_view("nodes/filter_reference", filter_reference_);
    optional_view("nodes/mobile", mobile_);
    optional_view("nodes/adapted", adapted_);
    node_skin_.archive_state(archive, prefix + "node_list_skin/");
    transfer_skin_.archive_state(archive, prefix + "transfer_list_skin/");
    long builds = list_builds_;
    archive_value(archive, prefix + "neighbour_list_builds", builds);
    archive_value(archive, prefix + "reset_stress_points", reset_stress_points_);
    archive_value(archive, prefix + "adapted_nodes", adapted_nodes_);
    if (!archive.restoring()) return;
    // Each skin's lists from the positions of their last build; then the pair data at the current ones.
    node_skin_.rebuild_as_recorded(
        exec_,
        [&](bool force) {
          if (force) rebuild_node_lists(), refresh_node_wall_pairs(true);
        },
        nodes_.position);
    transfer_skin_.rebuild_as_recorded(
        exec_,
        [&](bool force) {
          if (force) rebuild_transfer_lists(), refresh_stress_point_wall_pairs(true);
        },
        nodes_.position, points_.position);
    refresh_geometry(false);
    list_builds_ = builds;
    exec_.fence();
  }

  // ---- state ----
  const NodeSet<Dim, memory_space>& nodes() const { return nodes_; }
  const StressPointSet<Dim, memory_space>& stress_points() const { return points_; }
  const Vector& displacement() const { return displacement_; }
  /// Stress and plastic strain interpolated onto the nodes, and velocity onto the stress-points, as
  /// of the last RK4 stage. Call refresh_interpolated_fields() first to have them at the end-of-step
  /// state (output only: every stage transfers afresh, so the step itself does not need it).
  const Stress& node_stress() const { return node_stress_; }
  const Scalar& node_plastic_strain() const { return node_plastic_strain_; }
  void refresh_interpolated_fields() {
    apply_interpolation_weights(exec_, point_to_nodes_, point_pairs_.phi, nodes_.velocity, points_.velocity);
    apply_interpolation_weights(exec_, node_to_points_, node_pairs_.phi, points_.stress, node_stress_);
    apply_zero_stress_constraints(exec_, constraints_, node_stress_);
    const Kokkos::View<const Real**, Kokkos::LayoutLeft, memory_space> eps(points_.plastic_strain.data(),
                                                                           points_.size(), 1);
    const ComponentField<1, memory_space> node_eps(node_plastic_strain_.data(), nodes_.size());
    apply_interpolation_weights(exec_, node_to_points_, node_pairs_.phi, eps, node_eps);
    exec_.fence();
  }
  Real sound_speed() const override { return sound_speed_; }
  const NeighbourList<memory_space>& node_to_stress_points() const { return node_to_points_; }
  const NeighbourList<memory_space>& stress_point_to_nodes() const { return point_to_nodes_; }
  /// How often the neighbour lists were rebuilt (once at construction, then when a skin ran out).
  long neighbour_list_builds() const override { return list_builds_; }
  /// Nodes with no stress-point neighbour at the last geometry refresh (held at zero velocity when
  /// settings.zero_isolated_node_velocity).
  int isolated_nodes() const { return isolated_nodes_; }
  /// Nodes whose stress-points sat on them after the last step's adaptation ((B) or (C)).
  int adapted_nodes() const { return adapted_nodes_; }
  /// Concentration criterion: stress-points moved back to their initial offsets so far.
  long reset_stress_points() const { return reset_stress_points_; }

  // ---- PhaseOutput ----
  void refresh_for_output() override { refresh_interpolated_fields(); }
  Fields node_fields() const override {
    Fields f;
    f.position = nodes_.position, f.velocity = nodes_.velocity, f.displacement = displacement_;
    f.stress = node_stress_, f.plastic_strain = node_plastic_strain_, f.mass = nodes_.mass, f.density = nodes_.density;
    return f;
  }
  Fields stress_point_fields() const override {
    Fields f;
    f.position = points_.position, f.velocity = points_.velocity, f.stress = points_.stress;
    f.plastic_strain = points_.plastic_strain;
    return f;
  }
  Fields stress_carrier() const override {
    Fields f;
    f.position = points_.position, f.stress = points_.stress, f.mass = points_.mass, f.density = points_.density;
    return f;
  }

 private:
  static bool owned_motion(StressPointMotion motion) {
    return motion == StressPointMotion::FollowNode || motion == StressPointMotion::ConcentrationCriterion ||
           motion == StressPointMotion::VelocityVector;
  }
  bool adaptation() const { return settings_.adaptation.boundary || settings_.adaptation.isolated; }
  Scalar node_stage_density() const { return settings_.continuity_density ? density_.stage : nodes_.density; }

  /// The combinations a phase cannot run, before anything is allocated.
  void check_settings() const {
    const std::size_t n = nodes_.size(), m = points_.size();
    const auto& s = settings_;
    if (!(s.dt > 0)) throw std::invalid_argument("StressParticlePhase: dt must be > 0");
    if (s.transfer == NodeStressPointTransfer::OwnerAverage && (s.points_per_node < 1 || m != n * s.points_per_node))
      throw std::invalid_argument("StressParticlePhase: owner averaging needs points_per_node stress-points per node");
    if (s.update_positions == (s.point_motion == StressPointMotion::Fixed))
      throw std::invalid_argument(
          "StressParticlePhase: moving nodes need a stress-point motion, and fixed nodes StressPointMotion::Fixed");
    if (s.point_motion == StressPointMotion::VelocityVector &&
        (Dim != 2 || m != 2 * n || !(s.velocity_vector_radius > 0) || !(s.lattice_spacing > 0) ||
         s.motion_filter_steps < 1))
      throw std::invalid_argument(
          "StressParticlePhase: the velocity-vector approach needs 2D, two stress-points per node, r > 0, dx > 0 "
          "and motion_filter_steps >= 1");
    if (adaptation() && !s.update_positions)
      throw std::invalid_argument("StressParticlePhase: stress-point adaptation needs moving nodes");
    if (owned_motion(s.point_motion) || adaptation()) {
      auto owner = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), points_.owner);
      for (std::size_t j = 0; j < m; ++j)
        if (owner(j) < 0)
          throw std::invalid_argument(
              "StressParticlePhase: this stress-point motion (or adaptation) needs owned (outside) stress-points");
    }
  }

  /// The state the stress-point motion rule keeps between steps.
  void allocate_motion_state() {
    const std::size_t n = nodes_.size(), m = points_.size();
    const auto motion = settings_.point_motion;
    if (adaptation()) adapted_ = FlagField<memory_space>("nodes.adapted", n);
    if (owned_motion(motion)) {
      point_offset_ = Vector("stress_points.offset", m);
      stress_point_offsets(exec_, points_.position, nodes_.position, points_.owner, point_offset_);
    }
    if (motion == StressPointMotion::InterpolatedVelocity || motion == StressPointMotion::ConcentrationCriterion)
      sp_velocity_old_ = Vector("stress_points.velocity_old", m);
    if (motion == StressPointMotion::ConcentrationCriterion) {
      initial_offset_ = Vector("stress_points.initial_offset", m);
      Kokkos::deep_copy(exec_, initial_offset_, point_offset_);
      concentration_ = Scalar("nodes.concentration", n);
      initial_concentration_ = Scalar("nodes.initial_concentration", n);
    }
    if (motion == StressPointMotion::VelocityVector) {
      mobile_ = FlagField<memory_space>("nodes.mobile", n);  // all frozen until the first filter pass
      filter_reference_ = Vector("nodes.filter_reference", n);
      Kokkos::deep_copy(exec_, filter_reference_, nodes_.position);
    }
  }

  /// Neighbour lists, each set rebuilt when `force` or when its Verlet skin ran out, then everything
  /// that depends on positions: CSPM matrices, transfer weights, kernel gradients, wall pairs.
  void refresh_geometry(bool force) {
    const bool node_lists = node_skin_.expired(exec_, force, nodes_.position);
    const bool transfer_lists = transfer_skin_.expired(exec_, force, nodes_.position, points_.position);
    if (node_lists) rebuild_node_lists();
    if (transfer_lists) rebuild_transfer_lists();
    if (node_lists || transfer_lists) ++list_builds_;
    refresh_node_wall_pairs(node_lists);
    refresh_stress_point_wall_pairs(transfer_lists);
    refresh_transfer_geometry();
    if (settings_.zero_isolated_node_velocity) {
      if (isolated_.extent(0) != nodes_.size()) isolated_ = FlagField<memory_space>("nodes.isolated", nodes_.size());
      isolated_nodes_ = flag_nodes_without_stress_points(exec_, node_to_points_, node_phi_, isolated_);
    }
    // AV acts between nodes, the continuity density sums over them, and XSPH's next move reads W
    const bool xsph = settings_.update_positions && settings_.xsph_epsilon > 0;
    if (settings_.av_alpha > 0 || settings_.av_beta > 0 || settings_.continuity_density || xsph)
      update_pair_kernel_cache(exec_, node_to_nodes_, nodes_.position, nodes_.position, kernel_, node_node_pairs_,
                               xsph);
  }

  /// The node -> node list at the current node positions.
  void rebuild_node_lists() {
    const Real radius = node_skin_.radius();
    const auto node_grid = build_cell_grid(exec_, nodes_.position, radius);
    update_neighbour_list(exec_, node_to_nodes_, nodes_.position, node_grid, radius, SelfPairs::Include);
    node_skin_.record(exec_, nodes_.position);
  }

  /// The node -> stress-point list at the current positions, and the stress-point -> node list as its
  /// transpose (the same pairs; the slot map lets one pass refresh both, refresh_transfer_geometry).
  void rebuild_transfer_lists() {
    const Real radius = transfer_skin_.radius();
    const auto point_grid = build_cell_grid(exec_, points_.position, radius);
    update_neighbour_list(exec_, node_to_points_, nodes_.position, point_grid, radius, SelfPairs::Include);
    transpose_neighbour_list(exec_, node_to_points_, points_.size(), point_to_nodes_, point_slot_of_node_pair_);
    transfer_skin_.record(exec_, nodes_.position, points_.position);
  }

  /// Owner averaging and MLS weigh each list by its own rule; the other transfers refresh both at once.
  bool one_pass_transfer_refresh() const {
    return settings_.transfer != NodeStressPointTransfer::OwnerAverage &&
           settings_.interpolation != InterpolationMethod::Mls;
  }

  /// CSPM matrices, transfer weights and kernel gradients of both transfer lists.
  void refresh_transfer_geometry() {
    const std::size_t n = nodes_.size(), m = points_.size();
    if (settings_.cspm_divergence) {
      if (node_cspm_.extent(0) != n) node_cspm_ = TensorField<Dim, memory_space>("nodes.cspm_correction", n);
      compute_cspm_correction(exec_, node_to_points_, nodes_.position, points_.position, points_.mass, points_.density,
                              kernel_, node_cspm_);
    }
    if (settings_.cspm_velocity_gradient) {
      if (point_cspm_.extent(0) != m) point_cspm_ = TensorField<Dim, memory_space>("stress_points.cspm_correction", m);
      compute_cspm_correction(exec_, point_to_nodes_, points_.position, nodes_.position, nodes_.mass, nodes_.density,
                              kernel_, point_cspm_);
    }
    if (settings_.transfer == NodeStressPointTransfer::OwnerAverage) {
      compute_owner_weights(exec_, node_to_points_, points_.owner, true, node_phi_);
      compute_owner_weights(exec_, point_to_nodes_, points_.owner, false, point_phi_);
      update_transfer_pair_cache(exec_, node_to_points_, nodes_.position, points_.position, kernel_, node_phi_,
                                 node_cspm_, node_pairs_);
      update_transfer_pair_cache(exec_, point_to_nodes_, points_.position, nodes_.position, kernel_, point_phi_,
                                 point_cspm_, point_pairs_);
    } else if (one_pass_transfer_refresh()) {  // weights and gradients of both lists in one pass
      refresh_transfer_pairs_both_ways(exec_, settings_.interpolation, node_to_points_, point_to_nodes_,
                                       point_slot_of_node_pair_, nodes_.position, nodes_.mass, nodes_.density,
                                       points_.position, points_.mass, points_.density, kernel_, node_cspm_,
                                       point_cspm_, node_phi_, node_pairs_, point_phi_, point_pairs_);
    } else {  // weights and gradients in one pass per list
      refresh_transfer_pairs(exec_, settings_.interpolation, node_to_points_, nodes_.position, points_.position,
                             points_.mass, points_.density, kernel_, node_cspm_, node_phi_, node_pairs_);
      refresh_transfer_pairs(exec_, settings_.interpolation, point_to_nodes_, points_.position, nodes_.position,
                             nodes_.mass, nodes_.density, kernel_, point_cspm_, point_phi_, point_pairs_);
    }
  }

  /// Node -> dummy pairs (list rebuilt when `rebuild`) and the repulsion pairs.
  void refresh_node_wall_pairs(bool rebuild) {
    walls_.refresh_node_pairs(exec_, node_walls_, repulsion_pairs_, nodes_.position, kernel_, node_skin_.radius(),
                              rebuild);
  }
  /// Stress-point -> dummy pairs (list rebuilt when `rebuild`).
  void refresh_stress_point_wall_pairs(bool rebuild) {
    if (walls_.active())
      walls_.refresh(exec_, point_walls_, points_.position, kernel_, transfer_skin_.radius(), rebuild);
  }

  /// The once-per-step move: nodes by Eq. (4.113) or XSPH, stress-points by their motion rule, then
  /// the geometry refresh.
  void move_particles(Real dt, long step) {
    const auto motion = settings_.point_motion;
    const bool interpolated =
        motion == StressPointMotion::InterpolatedVelocity || motion == StressPointMotion::ConcentrationCriterion;
    const bool xsph_points = interpolated && settings_.point_xsph && settings_.xsph_epsilon > 0;
    if (interpolated) {  // u_sp^{n+1} (kept for output), and u_sp^n for Eq. (4.113)
      if (!xsph_points) apply_interpolation_weights(exec_, point_to_nodes_, point_pairs_.phi, u_old_, sp_velocity_old_);
      apply_interpolation_weights(exec_, point_to_nodes_, point_pairs_.phi, nodes_.velocity, points_.velocity);
    }
    update_positions(exec_, node_to_nodes_, node_node_pairs_.w, nodes_.position, nodes_.velocity, u_old_, nodes_.mass,
                     nodes_.density, kernel_, dt, settings_.xsph_epsilon, true, displacement_, displacement_scratch_,
                     xsph_volumes_);
    if (xsph_points) {
      // (D) with XSPH: dx_sp = sum_j phi_sj dx_j, the nodes' XSPH moves of this step interpolated
      // with the weights of the geometry they were computed on. (Without XSPH this equals (4.113)
      // with the interpolated velocities, the transfer being linear.) sp_velocity_old_ holds the move.
      apply_interpolation_weights(exec_, point_to_nodes_, point_pairs_.phi, displacement_scratch_, sp_velocity_old_);
      add_vector_field(exec_, sp_velocity_old_, points_.position);
    } else if (interpolated) {
      advance_with_mean_velocity(exec_, points_.position, sp_velocity_old_, points_.velocity, dt);
    } else {
      if (motion == StressPointMotion::VelocityVector) orient_velocity_vector_points(step);
      follow_owner_nodes(exec_, points_.position, nodes_.position, points_.owner, point_offset_);
    }
    if (adaptation()) {  // (B), (C)
      adapted_nodes_ = flag_adapted_nodes(exec_, settings_.adaptation, node_to_nodes_, nodes_.position, nodes_.velocity,
                                          node_walls_, walls_.dummies().position, kernel_.support_radius(), adapted_);
      if (adapted_nodes_ > 0)
        collapse_onto_flagged_owners(exec_, points_.position, nodes_.position, points_.owner, adapted_);
    }
    refresh_geometry(false);
    if (motion == StressPointMotion::ConcentrationCriterion) reset_dilute_points();
  }

  /// (F), Section 6.4.2: the motion filter every motion_filter_steps steps, then the offsets along
  /// the node velocities.
  void orient_velocity_vector_points(long step) {
    if (step % settings_.motion_filter_steps == 0)
      update_mobility(exec_, nodes_.position, filter_reference_, settings_.motion_filter_distance, mobile_);
    const Real dx = settings_.lattice_spacing;
    if constexpr (Dim == 2)
      orient_by_velocity(exec_, nodes_.velocity, mobile_, settings_.velocity_vector_radius, dx / 5, dx / 3,
                         point_offset_);
  }

  /// (E), Section 6.4.1, after the update: stress-points of dilute nodes back to their offsets.
  void reset_dilute_points() {
    stress_point_concentration(exec_, node_to_points_, nodes_.position, points_.position, points_.mass, points_.density,
                               kernel_, concentration_);
    const int moved =
        reset_dilute_stress_points(exec_, concentration_, initial_concentration_, settings_.concentration_threshold,
                                   points_.owner, nodes_.position, initial_offset_, points_.position);
    reset_stress_points_ += moved;
    if (moved > 0) refresh_geometry(false);
  }

  ExecSpace exec_;
  NodeSet<Dim, memory_space> nodes_;
  StressPointSet<Dim, memory_space> points_;
  Material material_;
  Kernel kernel_;
  StressParticleSettings<Dim> settings_;
  NodeConstraints<Dim, memory_space> constraints_;
  VerletSkin<Dim, memory_space> node_skin_;      // node -> node, node -> dummy
  VerletSkin<Dim, memory_space> transfer_skin_;  // node <-> stress-point, stress-point -> dummy
  NeighbourList<memory_space> node_to_points_, point_to_nodes_, node_to_nodes_;
  IndexField<memory_space> point_slot_of_node_pair_;       // transpose_neighbour_list(node_to_points_, ...)
  TensorField<Dim, memory_space> node_cspm_, point_cspm_;  // empty without CSPM
  InterpolationWeights<memory_space> node_phi_, point_phi_;
  TransferPairCache<Dim, memory_space> node_pairs_, point_pairs_;
  StagePairCache<ExecSpace, Dim> node_node_pairs_;              // node -> node kernel data, for AV and continuity
  ParticleVolumes<memory_space> point_volumes_, node_volumes_;  // of the stage's masses and densities
  DummyWalls<Dim, memory_space> walls_;
  NeighbourList<memory_space> repulsion_pairs_;                 // node -> repulsive boundary particles
  DummyWallPairs<Dim, memory_space> node_walls_, point_walls_;  // -> dummy pairs (inactive without walls)
  Vector point_offset_, sp_velocity_old_;
  Vector displacement_scratch_;
  ParticleVolumes<memory_space> xsph_volumes_;  // the nodes' V = m / rho for XSPH (end-of-step density)
  long list_builds_ = 0;
  FlagField<memory_space> isolated_;  // nodes without stress-point neighbours
  Vector initial_offset_, filter_reference_;
  Scalar concentration_, initial_concentration_;
  FlagField<memory_space> mobile_;
  long reset_stress_points_ = 0;
  FlagField<memory_space> adapted_;  // nodes adapted by (B)/(C) in the last step
  int adapted_nodes_ = 0;
  int isolated_nodes_ = 0;
  Stress node_stress_;
  Scalar node_plastic_strain_;
  Vector displacement_, u_old_;
  rk4::Field<Vector> velocity_;
  rk4::Field<Stress> stress_;
  rk4::Field<Scalar> plastic_;
  rk4::Field<Scalar> density_;  // nodes; empty with constant density
  Scalar point_stage_density_;  // the stress-points' density at the stage (continuity density only)
  Real sound_speed_ = 0;
};

}  // namespace spsph
