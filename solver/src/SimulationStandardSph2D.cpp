// Standard SPH simulations of 2D cases (every material x kernel), compiled on their own.
#include "StandardSphSetUp.hpp"

namespace spsph::setup {
template SimulationPtr<2> make_standard_sph_simulation<2>(const io::CaseConfig&, std::ostream*);
}  // namespace spsph::setup
