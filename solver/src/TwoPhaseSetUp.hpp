#pragma once
// A two-phase case ([[phase]] soil + water, [coupling]) -> a PhaseSimulation of the soil phase
// (either method), the water phase and their SoilWaterCoupling (thesis Chapter 8). Included by
// TwoPhaseStandardSph.cpp and TwoPhaseStressParticle.cpp, one soil method each.
//
// Masses and densities (spec 1.4, our reading; the thesis does not state them): the soil's nodes
// carry the partial density rho^(s) = phi_s0 rho_s and m = phi_s0 rho_s V0 (material.density is
// the grains' rho_s); the water's m = phi_w0 rho_w0 V0 with phi_w0 = 1 - phi_s0 where soil nodes
// are within the kernel's support at t = 0 (the CSPM phi_s of Eq. (8.35) there), 1 elsewhere, so
// that every SPH volume m / rho^(p) starts at V0.

#include "CaseSetUp.hpp"
#include "MakeSimulation.hpp"
#include "MaterialKernelDispatch.hpp"
#include "WaterSetUp.hpp"

#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/solver/PhaseSimulation.hpp>
#include <spsph/solver/SoilWaterCoupling.hpp>
#include <spsph/solver/WaterPhase.hpp>

#include <algorithm>
#include <memory>
#include <ostream>
#include <sstream>
#include <tuple>
#include <utility>

namespace spsph::setup {

/// The soil phase's case: its material at the partial density phi_s0 rho_s, and the continuity
/// density that evolves phi_s (Eq. (8.34) times rho_s) when the coupling asks for it.
inline io::CaseConfig partial_soil_config(const io::CaseConfig& config) {
  io::CaseConfig soil = config.phases.front();
  soil.material.density *= config.coupling.solid_fraction;
  if (config.coupling.evolve_solid_fraction) soil.method.density = io::DensityMode::Continuity;
  return soil;
}

inline SoilWaterSettings coupling_settings(const io::CaseConfig& config) {
  const auto& c = config.coupling;
  SoilWaterSettings s;
  s.grain_density = config.phases.front().material.density;
  s.drag.law = c.drag == io::DragLawChoice::Quadratic ? DragLaw::Quadratic
               : c.drag == io::DragLawChoice::Linear  ? DragLaw::Linear
                                                      : DragLaw::None;
  s.drag.grain_density = s.grain_density;
  s.drag.water_density = config.phases[1].material.density;
  double g2 = 0;
  for (int d = 0; d < config.dim; ++d) g2 += config.gravity.acceleration[d] * config.gravity.acceleration[d];
  s.drag.gravity = g2 > 0 ? std::sqrt(g2) : 9.81;
  s.drag.terminal_velocity = c.terminal_velocity;
  s.drag.particle_reynolds = c.particle_reynolds;
  s.drag.min_water_fraction = c.min_water_fraction;
  s.drag_start_time = c.drag_start_time;
  s.pore_pressure_cspm = c.pore_pressure_cspm;
  return s;
}

/// m_alpha *= phi_w0: 1 - phi_s0 at water nodes with soil nodes within `radius`, 1 elsewhere.
template <int Dim>
void scale_water_masses(const NodeSet<Dim, MS>& water, const NodeSet<Dim, MS>& soil, Real radius, Real phi_s0) {
  const auto list = find_neighbours(Exec(), water.position, soil.position, radius);
  const auto mass = water.mass;
  Kokkos::parallel_for(
      "spsph::initial_water_fraction", Kokkos::RangePolicy<Exec>(0, water.size()), KOKKOS_LAMBDA(const int a) {
        if (list.count(a) > 0) mass(a) *= 1 - phi_s0;
      });
  Exec().fence();
}

/// The linear drag relaxes the slip velocity at the rate C_D (1 / rho^(s) + 1 / rho^(w)); explicit
/// RK4 is stable while rate dt <= 2.78 (as for the damping, CaseChecks.cpp). Checked at phi_s0.
/// The quadratic law's rate grows with the slip and cannot be checked before the run.
inline void check_drag_stability(const io::CaseConfig& config, const SoilWaterSettings& coupling, double dt) {
  if (coupling.drag.law != DragLaw::Linear || config.time.force_dt) return;
  const double phi_s = config.coupling.solid_fraction;
  const double rate = coupling.drag.coefficient(phi_s) *
                      (1 / (phi_s * coupling.grain_density) + 1 / ((1 - phi_s) * coupling.drag.water_density));
  if (rate * dt <= 2.78) return;
  std::ostringstream msg;
  msg << config.source << ": coupling.drag: the linear drag relaxes the slip at " << rate
      << " 1/s (C_D = " << coupling.drag.coefficient(phi_s) << " kg/m^3/s at phi_s = " << phi_s << "); with dt = " << dt
      << " s that is " << rate * dt << " > 2.78 per step, where RK4 is unstable; raise "
      << "coupling.terminal_velocity or coupling.particle_reynolds, lower dt, or set time.force_dt = true";
  throw CaseSetupError(msg.str());
}

/// The simulation of `soil` (built from soil_config) with the case's water phase and coupling.
template <int Dim, class Soil, class Kernel>
SimulationPtr<Dim> couple_with_water(const io::CaseConfig& config, const io::CaseConfig& soil_config, Soil soil,
                                     const NodeSetUp<Dim>& soil_set_up, const Kernel& kernel, std::ostream* log) {
  const io::CaseConfig& water_config = config.phases[1];
  auto water_set_up = set_up_nodes<Dim>(water_config, log);
  auto settings = water_settings<Dim>(water_config, water_set_up, log);
  scale_water_masses<Dim>(water_set_up.nodes, soil_set_up.nodes, kernel.support_radius(),
                          config.coupling.solid_fraction);
  settings.dt = std::min(case_time_step(soil_config), case_time_step(water_config));
  const auto coupling = coupling_settings(config);
  check_drag_stability(config, coupling, settings.dt);
  using Water = WaterPhase<Dim, Kernel, Exec>;
  using Coupling = SoilWaterCoupling<Dim, Kernel, Exec>;
  using Two = PhaseSimulation<Dim, Exec, std::tuple<Soil, Water>, std::tuple<Coupling>>;
  if (log)
    *log << "two-phase: soil '" << config.phase_names[0] << "' (phi_s = " << config.coupling.solid_fraction
         << (config.coupling.evolve_solid_fraction ? ", evolving" : ", fixed") << ") and water '"
         << config.phase_names[1] << "', drag " << io::to_string(config.coupling.drag) << ", dt = " << settings.dt
         << " s\n";
  auto simulation = std::make_unique<Two>(settings.dt, std::move(soil), Water(water_set_up.nodes, kernel, settings),
                                          Coupling(kernel, coupling));
  const Real radius = (1 + settings.neighbour_skin) * kernel.support_radius();
  const auto walls = build_walls<Dim>(soil_config, soil_set_up.host_nodes, radius, log);
  if (walls.active()) simulation->set_walls(walls);
  return simulation;
}

}  // namespace spsph::setup
