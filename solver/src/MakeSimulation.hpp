#pragma once
// Case -> simulation, one function per method, each instantiated per dimension in its own file
// (SimulationStandardSph<D>D.cpp, SimulationStressParticle<D>D.cpp) so they compile in parallel.

#include <spsph/io/CaseConfig.hpp>
#include <spsph/solver/Simulation.hpp>

#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>

namespace spsph::setup {

template <int Dim>
using SimulationPtr = std::unique_ptr<Simulation<Dim, DefaultMemorySpace>>;

template <int Dim>
SimulationPtr<Dim> make_standard_sph_simulation(const io::CaseConfig& config, std::ostream* log);
template <int Dim>
SimulationPtr<Dim> make_stress_particle_simulation(const io::CaseConfig& config, std::ostream* log);
template <int Dim>
SimulationPtr<Dim> make_water_simulation(const io::CaseConfig& config, std::ostream* log);
/// Two-phase cases (TwoPhaseSetUp.hpp), 2D only (the case reader refuses other dimensions).
template <int Dim>
SimulationPtr<Dim> make_two_phase_standard_sph(const io::CaseConfig& config, std::ostream* log);
template <int Dim>
SimulationPtr<Dim> make_two_phase_stress_particle(const io::CaseConfig& config, std::ostream* log);
template <>
SimulationPtr<2> make_two_phase_standard_sph<2>(const io::CaseConfig& config, std::ostream* log);
template <>
SimulationPtr<2> make_two_phase_stress_particle<2>(const io::CaseConfig& config, std::ostream* log);

/// The simulation the case's method.name asks for.
template <int Dim>
SimulationPtr<Dim> make_simulation(const io::CaseConfig& config, std::ostream* log) {
  if (!config.phases.empty()) {
    if constexpr (Dim == 2) {
      if (config.method.method == io::Method::StressParticleSph) return make_two_phase_stress_particle<2>(config, log);
      return make_two_phase_standard_sph<2>(config, log);
    } else {
      throw std::logic_error("a two-phase case in " + std::to_string(Dim) + "D passed the case checks");
    }
  }
  if (config.method.method == io::Method::StressParticleSph) return make_stress_particle_simulation<Dim>(config, log);
  if (config.method.method == io::Method::WeaklyCompressibleSph) return make_water_simulation<Dim>(config, log);
  return make_standard_sph_simulation<Dim>(config, log);
}

}  // namespace spsph::setup
