#pragma once
// The coupling of a soil phase (StandardSphPhase or StressParticlePhase, whose node density is the
// partial density rho^(s) = phi_s rho_s) with a water phase (WaterPhase) overlapping it: thesis
// Chapter 8, Eqs. (8.34)-(8.55), erratum-fixed as kernels/SoilWaterCoupling.hpp says.
//
// Per RK4 stage, driven by PhaseSimulation:
//   prepare_rates  phi_s = rho^(s) / rho_s on the soil nodes (constant, or evolving with the soil's
//                  continuity density, which is Eq. (8.34) times rho_s); phi_s at the water nodes
//                  by CSPM (8.35), zero where no soil is near; the water's phi_w = 1 - phi_s
//   (the phases evaluate their own rates: effective stress on the soil, pressure on the water)
//   add_rates      p_w onto the soil nodes by CSPM (8.41) and its gradient on the soil (8.42);
//                  the drag R (8.51)-(8.55) on both, with the other phase's velocity by CSPM
// Once per step (after_move): the soil -> soil, soil -> water and water -> soil pair lists at the
// new positions, and W of the cross lists' pairs (positions do not change within a step). They are
// rebuilt every step and the coupling keeps nothing else between steps, so a checkpoint needs
// nothing from it.

#include <spsph/core/Types.hpp>
#include <spsph/kernels/CellGrid.hpp>
#include <spsph/kernels/CspmCorrection.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/PairKernelCache.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>
#include <spsph/kernels/SoilWaterCoupling.hpp>
#include <spsph/solver/PhaseStage.hpp>

#include <stdexcept>

namespace spsph {

struct SoilWaterSettings {
  Real grain_density = 0;           // rho_s, intrinsic [kg/m^3]: phi_s = rho^(s) / rho_s
  DragParameters drag{};            // law None: no drag (the thesis's initialisation and variant (a))
  Real drag_start_time = 0;         // [s] no drag before it (the thesis's settling behind the gate)
  bool pore_pressure_cspm = false;  // CSPM-corrected pore-pressure gradient (not in the thesis)
};

template <int Dim, class Kernel, class ExecSpace = DefaultExecSpace>
class SoilWaterCoupling {
 public:
  using memory_space = typename ExecSpace::memory_space;
  using Multi = MultiField<memory_space>;

  SoilWaterCoupling(const Kernel& kernel, const SoilWaterSettings& settings) : kernel_(kernel), settings_(settings) {
    if (!(settings.grain_density > 0)) throw std::invalid_argument("SoilWaterCoupling: grain_density must be > 0");
  }

  /// The pair lists at the current positions (and the scratch fields, sized to the phases).
  template <class Soil, class Water>
  void after_move(Soil& soil, Water& water) {
    const auto s = soil.stage(), w = water.stage();
    const Real radius = kernel_.support_radius();
    const auto soil_grid = build_cell_grid(exec_, s.position, radius);
    const auto water_grid = build_cell_grid(exec_, w.position, radius);
    update_neighbour_list(exec_, soil_soil_, s.position, soil_grid, radius, SelfPairs::Include);
    update_pair_kernel_cache(exec_, soil_soil_, s.position, s.position, kernel_, soil_soil_pairs_);
    update_neighbour_list(exec_, soil_water_, s.position, water_grid, radius, SelfPairs::Include);
    update_neighbour_list(exec_, water_soil_, w.position, soil_grid, radius, SelfPairs::Include);
    // W of the cross pairs: every interpolation of the step's stages reads them.
    update_pair_kernel_values(exec_, soil_water_, s.position, w.position, kernel_, soil_water_w_);
    update_pair_kernel_values(exec_, water_soil_, w.position, s.position, kernel_, water_soil_w_);
    if (settings_.pore_pressure_cspm) {
      if (soil_correction_.extent(0) != s.position.extent(0))
        soil_correction_ = TensorField<Dim, memory_space>("coupling.soil_cspm", s.position.extent(0));
      // The step's final density, not the stage buffer's (which holds the last stage's and is not
      // part of a checkpoint: with an evolving phi_s a restart then differed).
      compute_cspm_correction(exec_, soil_soil_, s.position, s.position, s.mass, soil.nodes().density, kernel_,
                              soil_correction_);
      // Soil nodes that have run almost alone (the debris flow's front, spray over the water) keep
      // the plain gradient: their near-singular correction blew the coarse variant (a) up.
      limit_cspm_correction(exec_, soil_correction_, kMaxPorePressureCorrectionGain);
    }
    const std::size_t ns = s.position.extent(0), nw = w.position.extent(0);
    if (soil_fraction_.extent(0) != ns) {
      soil_fraction_ = Multi("coupling.soil_solid_fraction", ns, 1);
      soil_pressure_ = Multi("coupling.soil_pore_pressure", ns, 1);
      soil_water_velocity_ = Multi("coupling.soil_water_velocity", ns, Dim);
    }
    if (water_fraction_.extent(0) != nw) {
      water_fraction_ = Multi("coupling.water_solid_fraction", nw, 1);
      water_partial_density_ = ScalarField<memory_space>("coupling.water_partial_density", nw);
      water_soil_velocity_ = Multi("coupling.water_soil_velocity", nw, Dim);
      water_pressure_ = Multi("coupling.water_pressure", nw, 1);
    }
  }

  /// phi_s on both node sets, and the water's phi_w, before the phases' rates.
  template <class Soil, class Water>
  void prepare_rates(Real /*t*/, Soil& soil, Water& water) {
    const auto s = soil.stage(), w = water.stage();
    const auto phi_s = soil_fraction_;
    const auto rho_s = s.density;
    const Real grain = settings_.grain_density;
    Kokkos::parallel_for(
        "spsph::soil_solid_fraction", Kokkos::RangePolicy<ExecSpace>(exec_, 0, rho_s.extent(0)),
        KOKKOS_LAMBDA(const int i) { phi_s(i, 0) = rho_s(i) / grain; });
    shepard_interpolate(exec_, water_soil_, water_soil_w_, s.mass, s.density, phi_s, water_fraction_);
    const auto phi_alpha = water_fraction_;
    const auto phi_w = water.water_fraction();
    Kokkos::parallel_for(
        "spsph::water_fraction", Kokkos::RangePolicy<ExecSpace>(exec_, 0, phi_w.extent(0)),
        KOKKOS_LAMBDA(const int a) { phi_w(a) = 1 - phi_alpha(a, 0); });
  }

  /// Pore pressure and drag, after the phases' rates (the water's stage pressure is then known).
  template <class Soil, class Water>
  void add_rates(Real t, Soil& soil, Water& water) {
    const auto s = soil.stage(), w = water.stage();
    const auto phi_w = water.water_fraction();
    const auto rho_w = w.density;
    const auto partial = water_partial_density_;
    const auto p_water = water.pressure();
    const auto p_multi = water_pressure_;
    Kokkos::parallel_for(
        "spsph::water_partial_density", Kokkos::RangePolicy<ExecSpace>(exec_, 0, rho_w.extent(0)),
        KOKKOS_LAMBDA(const int a) {
          partial(a) = phi_w(a) * rho_w(a);
          p_multi(a, 0) = p_water(a);
        });
    // Eq. (8.41), then the erratum-fixed (8.42) on the soil
    shepard_interpolate(exec_, soil_water_, soil_water_w_, w.mass, partial, p_multi, soil_pressure_);
    add_pore_pressure_gradient(exec_, soil_soil_, soil_soil_pairs_, s.mass, s.density, column(soil_fraction_),
                               column(soil_pressure_), soil_correction_, s.acceleration);
    if (settings_.drag.law == DragLaw::None || t < settings_.drag_start_time) return;
    // Eq. (8.55): each phase's velocity at the other's nodes; then (8.53)-(8.54)
    shepard_interpolate(exec_, soil_water_, soil_water_w_, w.mass, partial, w.velocity, soil_water_velocity_);
    shepard_interpolate(exec_, water_soil_, water_soil_w_, s.mass, s.density, s.velocity, water_soil_velocity_);
    add_drag(exec_, settings_.drag, true, s.velocity, as_vector(soil_water_velocity_), column(soil_fraction_),
             s.density, s.acceleration);
    add_drag(exec_, settings_.drag, false, w.velocity, as_vector(water_soil_velocity_), column(water_fraction_),
             partial, w.acceleration);
  }

  /// p_w interpolated onto the soil nodes at the last stage (for output).
  ScalarField<memory_space> soil_pore_pressure() const { return column(soil_pressure_); }
  const SoilWaterSettings& settings() const { return settings_; }

 private:
  static ScalarField<memory_space> column(const Multi& m) { return Kokkos::subview(m, Kokkos::ALL, 0); }
  static VectorField<Dim, memory_space> as_vector(const Multi& m) {
    return VectorField<Dim, memory_space>(m.data(), m.extent(0));
  }

  ExecSpace exec_;
  Kernel kernel_;
  SoilWaterSettings settings_;
  NeighbourList<memory_space> soil_soil_, soil_water_, water_soil_;
  Kokkos::View<Real*, memory_space> soil_water_w_, water_soil_w_;  // W of the cross lists' pairs
  PairKernelCache<Dim, memory_space> soil_soil_pairs_;
  TensorField<Dim, memory_space> soil_correction_;  // empty unless pore_pressure_cspm
  // Above it the plain gradient is used: 4 is a corner (a quarter support) with margin.
  static constexpr Real kMaxPorePressureCorrectionGain = 4;
  Multi soil_fraction_, soil_pressure_, soil_water_velocity_;
  Multi water_fraction_, water_soil_velocity_, water_pressure_;
  ScalarField<memory_space> water_partial_density_;
};

}  // namespace spsph
