#pragma once
// Standard (collocated) SPH for soils: velocity and stress on the same nodes, Eqs. (4.47)-(4.50),
// integrated with classic RK4 (4.107)-(4.112); positions once per step, (4.113)-(4.115).
//
// Per RK4 stage (Section 4.6 / L1717-1769 order): constraints and stress return on the stage state
// -> velocity gradient and acceleration (stress divergence, AV, body force, damping) in one pass
// over the pairs -> stress rate (Jaumann + material) and density rate -> stage update. CSPM
// matrices are computed once per step (positions are fixed within a step).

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
#include <spsph/kernels/StandardSphRates.hpp>
#include <spsph/kernels/StressRate.hpp>
#include <spsph/kernels/VelocityGradient.hpp>
#include <spsph/solver/DummyWalls.hpp>
#include <spsph/solver/Rk4.hpp>
#include <spsph/solver/StageParameters.hpp>

#include <stdexcept>

namespace spsph {

template <int Dim>
struct StandardSphSettings {
  Real dt = 0;                // [s]
  Real smoothing_length = 0;  // h [m]
  Real av_alpha = 0, av_beta = 0;
  Real av_sound_speed = 0;  // c in the AV [m/s]; 0: the material's sqrt(E / rho)
  Real damping = 0;         // mu_d [1/s]
  Vec<Dim> gravity{};
  Real gravity_ramp_time = 0;  // [s]; 0: full gravity from t = 0
  bool cspm = false;
  bool continuity_density = false;  // else constant density
  bool update_positions = true;
  Real xsph_epsilon = 0;
  /// Verlet skin, as a fraction of the kernel support: the neighbour list holds pairs up to
  /// (1 + skin) x support and is rebuilt only once some node has moved skin x support / 2 since
  /// the last build (pairs beyond the support contribute exactly zero).
  Real neighbour_skin = 0.1;
  /// Monaghan / Gray artificial stress, Eqs. (4.82)-(4.90) (2D): epsilon (0: off), exponent n and
  /// the initial particle spacing dx of f_ij = W(r_ij) / W(dx). Between nodes only: a dummy node
  /// mirrors its partner's stress, and the wall already holds the material back.
  Real artificial_stress_epsilon = 0;
  Real artificial_stress_exponent = 2.5;
  Real lattice_spacing = 0;
  /// Xu & Yu (2018) particle shifting after each position update, Eqs. (4.91)-(4.97), with the
  /// free surface found by Marrone et al. (2010) (kernels/FreeSurface.hpp); 2D.
  bool particle_shifting = false;
  ParticleShiftingParameters shifting{};
};

template <int Dim, class Material, class Kernel, class ExecSpace = DefaultExecSpace>
class StandardSphSolver {
 public:
  using memory_space = typename ExecSpace::memory_space;
  static constexpr int stress_components = StressLayout<Dim>::count;
  using Stress = ComponentField<stress_components, memory_space>;
  using Vector = VectorField<Dim, memory_space>;
  using Scalar = ScalarField<memory_space>;

  StandardSphSolver(NodeSet<Dim, memory_space> nodes, const Material& material, const Kernel& kernel,
                    const StandardSphSettings<Dim>& settings, NodeConstraints<Dim, memory_space> constraints)
      : nodes_(nodes), material_(material), kernel_(kernel), settings_(settings), constraints_(constraints) {
    if (!(settings.dt > 0)) throw std::invalid_argument("StandardSphSolver: dt must be > 0");
    const std::size_t n = nodes.size();
    stress_ = Stress("nodes.stress", n);
    plastic_strain_ = Scalar("nodes.plastic_strain", n);
    initial_position_ = Vector("nodes.initial_position", n);
    Kokkos::deep_copy(initial_position_, nodes.position);
    u_stage_ = Vector("rk4.u_stage", n), u_acc_ = Vector("rk4.u_acc", n), u_rate_ = Vector("rk4.u_rate", n);
    s_stage_ = Stress("rk4.s_stage", n), s_acc_ = Stress("rk4.s_acc", n), s_rate_ = Stress("rk4.s_rate", n);
    e_stage_ = Scalar("rk4.e_stage", n), e_acc_ = Scalar("rk4.e_acc", n), e_rate_ = Scalar("rk4.e_rate", n);
    r_stage_ = Scalar("rk4.r_stage", n), r_acc_ = Scalar("rk4.r_acc", n), r_rate_ = Scalar("rk4.r_rate", n);
    u_old_ = Vector("nodes.u_old", n);
    displacement_scratch_ = Vector("nodes.displacement_scratch", n);
    displacement_ = Vector("nodes.displacement", n);
    // One material of uniform initial density: c from rho_0 of the first node.
    if (n > 0) {
      auto rho0 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(nodes_.density, 0));
      sound_speed_ = material_.sound_speed(rho0());
    }
    velocity_gradient_ = TensorField<Dim, memory_space>("nodes.velocity_gradient", n);
    if (settings.artificial_stress_epsilon > 0) {
      if (!(settings.lattice_spacing > 0))
        throw std::invalid_argument("StandardSphSolver: artificial stress needs lattice_spacing > 0");
      artificial_stress_ = TensorField<Dim, memory_space>("nodes.artificial_stress", n);
    }
    if (settings.cspm) cspm_ = TensorField<Dim, memory_space>("nodes.cspm_inverse", n);
    apply_node_constraints(exec_, constraints_, nodes_.velocity, stress_);
    position_at_build_ = Vector("nodes.position_at_list_build", n);
    refresh_neighbours(true);
  }

  /// Sets the initial stress (e.g. a geostatic state) before the first step.
  void set_stress(const Stress& s) {
    Kokkos::deep_copy(stress_, s);
    apply_node_constraints(exec_, constraints_, nodes_.velocity, stress_);
  }

  /// Rigid walls of dummy nodes (Section 4.4.1), before the first step.
  void set_walls(const DummyWalls<Dim, memory_space>& walls) {
    if (walls.active() && settings_.cspm)
      throw std::invalid_argument("StandardSphSolver: dummy-node walls are not combined with CSPM");
    walls_ = walls;
    refresh_walls(true);
  }
  const DummyWalls<Dim, memory_space>& walls() const { return walls_; }

  /// One RK4 step of size dt; positions (and the neighbour list) are updated at its end.
  void step() {
    Kokkos::deep_copy(exec_, u_stage_, nodes_.velocity);
    Kokkos::deep_copy(exec_, s_stage_, stress_);
    Kokkos::deep_copy(exec_, e_stage_, plastic_strain_);
    Kokkos::deep_copy(exec_, r_stage_, nodes_.density);
    Kokkos::deep_copy(exec_, u_old_, nodes_.velocity);
    const Real dt = settings_.dt;
    for (int s = 0; s < 4; ++s) {
      const Real t_stage = time_ + rk4::stage_time[s] * dt;
      evaluate_rates(t_stage);
      const bool last = s == 3;
      const Real next = last ? 0 : rk4::stage_time[s + 1] * dt;
      const Real w = rk4::weight[s] * dt;
      rk4::accumulate_stage(exec_, nodes_.velocity, u_rate_, u_acc_, u_stage_, w, next, s == 0, last);
      rk4::accumulate_stage(exec_, stress_, s_rate_, s_acc_, s_stage_, w, next, s == 0, last);
      rk4::accumulate_stage(exec_, plastic_strain_, e_rate_, e_acc_, e_stage_, w, next, s == 0, last);
      if (settings_.continuity_density)
        rk4::accumulate_stage(exec_, nodes_.density, r_rate_, r_acc_, r_stage_, w, next, s == 0, last);
      const Real t_next = last ? time_ + dt : time_ + next;
      if (last) {
        apply_node_constraints(exec_, constraints_, nodes_.velocity, stress_);
        return_stresses_to_yield_surface<ExecSpace, Dim, memory_space>(exec_, stress_, plastic_strain_, material_,
                                                                       t_next);
      } else {
        apply_node_constraints(exec_, constraints_, u_stage_, s_stage_);
        return_stresses_to_yield_surface<ExecSpace, Dim, memory_space>(exec_, s_stage_, e_stage_, material_, t_next);
      }
    }
    ++steps_;
    time_ = static_cast<Real>(steps_) * dt;  // not a running sum: no drift over 1e5 steps
    update_positions(exec_, list_, nodes_.position, nodes_.velocity, u_old_, nodes_.mass, nodes_.density, kernel_, dt,
                     settings_.xsph_epsilon, settings_.update_positions, displacement_, displacement_scratch_);
    if (settings_.update_positions) refresh_neighbours(false);
    if (settings_.particle_shifting) shift_and_refresh(dt);
    exec_.fence();
  }

  Real time() const { return time_; }
  long steps() const { return steps_; }
  const NodeSet<Dim, memory_space>& nodes() const { return nodes_; }
  const Stress& stress() const { return stress_; }
  const Scalar& plastic_strain() const { return plastic_strain_; }
  const Vector& initial_position() const { return initial_position_; }
  /// Displacement since t = 0, accumulated also when positions are not updated.
  const Vector& displacement() const { return displacement_; }
  const NeighbourList<memory_space>& neighbours() const { return list_; }
  /// How often the neighbour list was rebuilt (once at construction, then when the skin ran out).
  long neighbour_list_builds() const { return list_builds_; }
  const StandardSphSettings<Dim>& settings() const { return settings_; }
  /// Particle shifting: nodes found on the free surface at the last step.
  long free_surface_nodes() const { return surface_nodes_; }
  Real sound_speed() const { return sound_speed_; }

 private:
  /// After the positions moved: rebuild the list if the skin is used up (or `force`), then refresh
  /// everything that depends on the positions (pair kernel data, CSPM matrices).
  void refresh_neighbours(bool force) {
    const Real support = kernel_.support_radius();
    const Real skin = settings_.update_positions ? settings_.neighbour_skin * support : Real(0);
    const bool rebuild = force || 2 * max_displacement(exec_, nodes_.position, position_at_build_) > skin;
    if (rebuild) {
      const auto grid = build_cell_grid(exec_, nodes_.position, support + skin);
      update_neighbour_list(exec_, list_, nodes_.position, grid, support + skin, SelfPairs::Include);
      Kokkos::deep_copy(exec_, position_at_build_, nodes_.position);
      ++list_builds_;
    }
    refresh_walls(rebuild);
    update_pair_kernel_cache(exec_, list_, nodes_.position, nodes_.position, kernel_, pairs_);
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
      DummySources<Dim, memory_space> dummies;
      if (walls_.active()) {
        dummies.list = node_walls_.list;
        dummies.position = walls_.dummies().position;
        dummies.mass = walls_.dummies().mass;
        dummies.density = walls_.dummies().density;
      }
      surface_nodes_ = static_cast<long>(detect_free_surface(exec_, list_, nodes_.position, nodes_.mass, nodes_.density,
                                                             dummies, kernel_, surface_, lambda_, normal_));
      shift_particles(exec_, list_, nodes_.position, nodes_.velocity, stress_, nodes_.mass, nodes_.density, dummies,
                      surface_, normal_, kernel_, dt, settings_.shifting, shift_scratch_, plastic_strain_);
      add_vector_field(exec_, shift_scratch_.shift, displacement_);
      refresh_neighbours(false);
    } else {
      (void)dt;
      throw std::invalid_argument("StandardSphSolver: particle shifting is implemented in 2D only");
    }
  }

  void refresh_walls(bool rebuild) {
    if (!walls_.active()) return;
    const Real support = kernel_.support_radius();
    const Real skin = settings_.update_positions ? settings_.neighbour_skin * support : Real(0);
    walls_.refresh_node_pairs(exec_, node_walls_, repulsion_pairs_, nodes_.position, kernel_, support + skin, rebuild);
  }

  /// Rates of the stage state (u_stage_, s_stage_, e_stage_, r_stage_) at time t.
  void evaluate_rates(Real t) {
    const Scalar density = settings_.continuity_density ? r_stage_ : nodes_.density;
    MomentumParameters<Dim> params = stage_momentum_parameters<Dim>(settings_, sound_speed_, t);
    params.cspm = settings_.cspm;
    compute_standard_sph_rates(exec_, list_, pairs_, u_stage_, nodes_.mass, density, s_stage_, params, cspm_,
                               velocity_gradient_, u_rate_, node_walls_);
    walls_.add_repulsion(exec_, repulsion_pairs_, nodes_.position, u_rate_);
    if constexpr (Dim <= 2) {  // (2D, and uniaxial in 1D)
      if (settings_.artificial_stress_epsilon > 0) {
        compute_artificial_stress<ExecSpace, Dim, memory_space>(
            exec_, s_stage_, density, settings_.artificial_stress_epsilon, artificial_stress_);
        add_artificial_stress_acceleration(exec_, list_, pairs_, kernel_, nodes_.mass, artificial_stress_,
                                           settings_.artificial_stress_exponent, settings_.lattice_spacing, u_rate_);
      }
    }
    compute_stress_rate<ExecSpace, Dim, memory_space>(exec_, velocity_gradient_, s_stage_, e_stage_, density, material_,
                                                      t, s_rate_, e_rate_, r_rate_);
  }

  ExecSpace exec_;
  NodeSet<Dim, memory_space> nodes_;
  Material material_;
  Kernel kernel_;
  StandardSphSettings<Dim> settings_;
  NodeConstraints<Dim, memory_space> constraints_;
  NeighbourList<memory_space> list_;
  PairKernelCache<Dim, memory_space> pairs_;  // x_ij, grad W_ij of list_, refreshed every step
  DummyWalls<Dim, memory_space> walls_;
  NeighbourList<memory_space> repulsion_pairs_;   // node -> repulsive boundary particles
  DummyWallPairs<Dim, memory_space> node_walls_;  // node -> dummy pairs (inactive without walls)
  Vector position_at_build_;
  long list_builds_ = 0;
  Stress stress_;
  Scalar plastic_strain_;
  Vector initial_position_;
  Real sound_speed_ = 0;
  Vector u_stage_, u_acc_, u_rate_, u_old_, displacement_, displacement_scratch_;
  Stress s_stage_, s_acc_, s_rate_;
  Scalar e_stage_, e_acc_, e_rate_;
  Scalar r_stage_, r_acc_, r_rate_;
  TensorField<Dim, memory_space> velocity_gradient_;
  TensorField<Dim, memory_space> cspm_;  // empty unless settings.cspm
  FlagField<memory_space> surface_;      // particle shifting: free-surface flags, lambda, normals
  Scalar lambda_;
  Vector normal_;
  ParticleShiftingScratch<Dim, memory_space> shift_scratch_;
  long surface_nodes_ = 0;
  TensorField<Dim, memory_space> artificial_stress_;  // R of Eqs. (4.82)-(4.90); empty unless enabled
  Real time_ = 0;
  long steps_ = 0;
};

}  // namespace spsph
