// Two-phase cases with a Standard SPH soil phase (every material x kernel), compiled on their own.
#include "StandardSphSetUp.hpp"
#include "TwoPhaseSetUp.hpp"

namespace spsph::setup {

template <>
SimulationPtr<2> make_two_phase_standard_sph<2>(const io::CaseConfig& config, std::ostream* log) {
  const io::CaseConfig soil_config = partial_soil_config(config);
  const auto set_up = set_up_nodes<2>(soil_config, log);
  const auto settings = standard_sph_settings<2>(soil_config);
  return with_material_and_kernel<2>(soil_config, [&](const auto& material, const auto& kernel) -> SimulationPtr<2> {
    using Material = std::decay_t<decltype(material)>;
    using Kernel = std::decay_t<decltype(kernel)>;
    StandardSphPhase<2, Material, Kernel, Exec> soil(set_up.nodes, material, kernel, settings, set_up.constraints);
    return couple_with_water<2>(config, soil_config, std::move(soil), set_up, kernel, log);
  });
}

}  // namespace spsph::setup
