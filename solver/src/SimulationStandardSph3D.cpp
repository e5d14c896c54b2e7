// Standard SPH simulations of 3D cases (every material x kernel), compiled on their own.
#include "StandardSphSetUp.hpp"

namespace spsph::setup {
template SimulationPtr<3> make_standard_sph_simulation<3>(const io::CaseConfig&, std::ostream*);
}  // namespace spsph::setup
