// Stress-Particle SPH simulations of 3D cases (every material x kernel), compiled on their own.
#include "StressParticleSetUp.hpp"

namespace spsph::setup {
template SimulationPtr<3> make_stress_particle_simulation<3>(const io::CaseConfig&, std::ostream*);
}  // namespace spsph::setup
