// Stress-Particle SPH simulations of 2D cases (every material x kernel), compiled on their own.
#include "StressParticleSetUp.hpp"

namespace spsph::setup {
template SimulationPtr<2> make_stress_particle_simulation<2>(const io::CaseConfig&, std::ostream*);
}  // namespace spsph::setup
