// The stress-points of a stress_particle_sph case: inside (in the quads between nodes, per block)
// or outside (owned by each node), Section 4.8.

#include "CaseSetUp.hpp"

#include <spsph/core/Lattice.hpp>
#include <spsph/core/StressPointLayout.hpp>

#include <string>
#include <vector>

namespace spsph::setup {

template <int Dim>
StressPointSet<Dim, MS> build_stress_points(const io::CaseConfig& config, const NodeSet<Dim, MS>& nodes) {
  const auto& sp = config.stress_points;
  try {
    if (sp.approach == io::StressPointApproach::Outside) {
      StressPointLayoutOptions layout;
      layout.offset_fraction = sp.offset;
      return make_outside_stress_points<Dim, MS>(nodes, config.dx, parse_outside_configuration(sp.configuration),
                                                 layout);
    }
    // Inside: the quads of every block (node-centred lattices), concatenated.
    std::vector<StressPointSet<Dim, Kokkos::HostSpace>> parts;
    std::size_t total = 0;
    for (std::size_t b = 0; b < config.blocks.size(); ++b) {
      const auto block = lattice_block<Dim>(config, b);
      parts.push_back(make_inside_stress_points<Dim, Kokkos::HostSpace>(
          block, parse_inside_configuration(sp.configuration == "SP2_reflected" ? "SP2Reflected" : sp.configuration)));
      total += parts.back().size();
    }
    StressPointSet<Dim, Kokkos::HostSpace> all(total);
    std::size_t offset = 0;
    for (const auto& part : parts) {
      for (std::size_t j = 0; j < part.size(); ++j) {
        for (int d = 0; d < Dim; ++d) all.position(offset + j, d) = part.position(j, d);
        all.mass(offset + j) = part.mass(j);
        all.density(offset + j) = part.density(j);
      }
      offset += part.size();
    }
    StressPointSet<Dim, MS> out(total);
    Kokkos::deep_copy(out.position, all.position);
    Kokkos::deep_copy(out.mass, all.mass);
    Kokkos::deep_copy(out.density, all.density);
    return out;
  } catch (const std::invalid_argument& e) {
    throw CaseSetupError(config.source + ": stress_points: " + e.what());
  }
}

template StressPointSet<1, MS> build_stress_points<1>(const io::CaseConfig&, const NodeSet<1, MS>&);
template StressPointSet<2, MS> build_stress_points<2>(const io::CaseConfig&, const NodeSet<2, MS>&);
template StressPointSet<3, MS> build_stress_points<3>(const io::CaseConfig&, const NodeSet<3, MS>&);

}  // namespace spsph::setup
