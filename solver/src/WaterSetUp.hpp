#pragma once
// The water phase of a case (WaterSetUp.cpp): its settings and hydrostatic start, for the
// one-phase water simulation and the two-phase set-up (TwoPhaseSetUp.hpp).

#include "CaseSetUp.hpp"

#include <spsph/solver/WaterPhase.hpp>

#include <iosfwd>

namespace spsph::setup {

/// The hydrostatic start of a wcsph case's nodes (sets their densities), or a disabled one.
template <int Dim>
HydrostaticStart<Dim> hydrostatic_state(const io::CaseConfig& config, NodeSet<Dim, Kokkos::HostSpace>& nodes,
                                        const TaitWater& water);

/// The water phase's settings; sets the nodes' initial densities (host and device).
template <int Dim>
WaterSettings<Dim> water_settings(const io::CaseConfig& config, NodeSetUp<Dim>& set_up, std::ostream* log);

}  // namespace spsph::setup
