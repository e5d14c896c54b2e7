// A wcsph case (material.model = "water") -> a one-phase water simulation: the nodes of its
// blocks, Tait's equation of state, the hydrostatic start, and the walls' dummy nodes.

#include "WaterSetUp.hpp"

#include "MakeSimulation.hpp"
#include "MaterialKernelDispatch.hpp"

#include <spsph/solver/WaterSolver.hpp>

#include <algorithm>
#include <limits>
#include <memory>
#include <ostream>
#include <type_traits>

namespace spsph::setup {

TaitWater make_water(const io::MaterialConfig& m) {
  TaitWater w;
  w.reference_density = m.density;
  w.sound_speed = m.sound_speed;
  w.exponent = m.tait_exponent;
  return w;
}

bool hydrostatic_start(const io::CaseConfig& config) {
  if (config.method.initial_pressure_given) return config.method.initial_pressure == io::InitialPressure::Hydrostatic;
  return config.gravity.ramp_time == 0;  // under a ramp, gravity at t = 0 is zero
}

/// The hydrostatic start of the case's nodes: densities from the inverse equation of state under
/// the free surface, which lies half a spacing above the highest node (against gravity), where its
/// cell ends, or at it for node-centred blocks with face volume fractions (the top row carries half
/// a cell). Then p at the floor is the weight of the water above it.
template <int Dim>
HydrostaticStart<Dim> hydrostatic_state(const io::CaseConfig& config, NodeSet<Dim, Kokkos::HostSpace>& nodes,
                                        const TaitWater& water) {
  HydrostaticStart<Dim> start;
  if (!hydrostatic_start(config)) return start;
  start.enabled = true;
  for (int d = 0; d < Dim; ++d) start.gravity[d] = config.gravity.acceleration[d];
  auto position = [&](std::size_t i, Real(&x)[Dim]) {
    for (int d = 0; d < Dim; ++d) x[d] = nodes.position(i, d);
  };
  Real top = -std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    Real x[Dim];
    position(i, x);
    top = std::max(top, start.height(x));
  }
  const auto& first = config.blocks.front();
  const bool half_cell_on_top = first.placement == io::Placement::NodeCentred && first.face_volume_fractions;
  start.surface_height = top + (half_cell_on_top ? 0 : 0.5 * config.dx);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    Real x[Dim];
    position(i, x);
    nodes.density(i) = start.density(water, x);
  }
  return start;
}

template HydrostaticStart<1> hydrostatic_state<1>(const io::CaseConfig&, NodeSet<1, Kokkos::HostSpace>&,
                                                  const TaitWater&);
template HydrostaticStart<2> hydrostatic_state<2>(const io::CaseConfig&, NodeSet<2, Kokkos::HostSpace>&,
                                                  const TaitWater&);
template HydrostaticStart<3> hydrostatic_state<3>(const io::CaseConfig&, NodeSet<3, Kokkos::HostSpace>&,
                                                  const TaitWater&);

template <int Dim>
WaterSettings<Dim> water_settings(const io::CaseConfig& config, NodeSetUp<Dim>& set_up, std::ostream* log) {
  WaterSettings<Dim> settings;
  set_common_settings<Dim>(config, settings);
  settings.water = make_water(config.material);
  settings.density_diffusion = config.method.density_diffusion;
  settings.hydrostatic = hydrostatic_state<Dim>(config, set_up.host_nodes, settings.water);
  Kokkos::deep_copy(set_up.nodes.density, set_up.host_nodes.density);
  if (log && settings.hydrostatic.enabled)
    *log << "water: hydrostatic start below the free surface at height " << settings.hydrostatic.surface_height
         << " m\n";
  return settings;
}

template WaterSettings<1> water_settings<1>(const io::CaseConfig&, NodeSetUp<1>&, std::ostream*);
template WaterSettings<2> water_settings<2>(const io::CaseConfig&, NodeSetUp<2>&, std::ostream*);
template WaterSettings<3> water_settings<3>(const io::CaseConfig&, NodeSetUp<3>&, std::ostream*);

template <int Dim>
SimulationPtr<Dim> make_water_simulation(const io::CaseConfig& config, std::ostream* log) {
  auto set_up = set_up_nodes<Dim>(config, log);
  const auto settings = water_settings<Dim>(config, set_up, log);
  return with_kernel<Dim>(config, [&](const auto& kernel) -> SimulationPtr<Dim> {
    using Kernel = std::decay_t<decltype(kernel)>;
    auto simulation = std::make_unique<WaterSolver<Dim, Kernel, Exec>>(set_up.nodes, kernel, settings);
    const Real radius = (1 + settings.neighbour_skin) * kernel.support_radius();
    const auto walls = build_walls<Dim>(config, set_up.host_nodes, radius, log);
    if (walls.active()) simulation->set_walls(walls);
    return simulation;
  });
}

template SimulationPtr<1> make_water_simulation<1>(const io::CaseConfig&, std::ostream*);
template SimulationPtr<2> make_water_simulation<2>(const io::CaseConfig&, std::ostream*);
template SimulationPtr<3> make_water_simulation<3>(const io::CaseConfig&, std::ostream*);

}  // namespace spsph::setup
