// Standard SPH simulations of 1D cases (every material x kernel), compiled on their own.
#include "StandardSphSetUp.hpp"

namespace spsph::setup {
template SimulationPtr<1> make_standard_sph_simulation<1>(const io::CaseConfig&, std::ostream*);
}  // namespace spsph::setup
