#include <spsph/io/CaseConfig.hpp>
#include <spsph/io/Names.hpp>

namespace spsph::io {

const char* to_string(Method m) { return m == Method::StandardSph ? "standard_sph" : "stress_particle_sph"; }

const char* to_string(MaterialModel m) {
  switch (m) {
    case MaterialModel::LinearElastic:
      return "linear_elastic";
    case MaterialModel::DruckerPrager:
      return "drucker_prager";
    case MaterialModel::PerzynaVonMises:
      return "perzyna_von_mises";
  }
  return "unknown";
}

const char* to_string(DensityMode m) { return m == DensityMode::Constant ? "constant" : "continuity"; }

}  // namespace spsph::io
