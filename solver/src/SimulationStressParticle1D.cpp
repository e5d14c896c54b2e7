// Stress-Particle SPH simulations of 1D cases (every material x kernel), compiled on their own.
#include "StressParticleSetUp.hpp"

namespace spsph::setup {
template SimulationPtr<1> make_stress_particle_simulation<1>(const io::CaseConfig&, std::ostream*);
}  // namespace spsph::setup
