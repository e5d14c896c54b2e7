#include "InfoCommand.hpp"

#include <spsph/core/BuildInfo.hpp>
#include <spsph/core/ParallelSettings.hpp>

#include <nlohmann/json.hpp>

#include <string>

namespace spsph::app {

namespace {
std::string join(const std::vector<std::string>& items, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? sep : "") + items[i];
  return s;
}
}  // namespace

int run_info(const InfoOptions& options, std::ostream& out) {
  const BuildInfo info = build_info();
  const int concurrency = default_concurrency();
  const ParallelSettings parallel = parallel_settings();
  if (options.json) {
    const nlohmann::ordered_json doc = {{"spsph_version", info.spsph_version},
                                        {"build_type", info.build_type},
                                        {"compiler", info.compiler},
                                        {"cpu_target", info.cpu_target},
                                        {"simd_lanes", info.simd_lanes},
                                        {"kokkos_version", info.kokkos_version},
                                        {"kokkos_backends", info.kokkos_backends},
                                        {"backend", info.default_backend},
                                        {"concurrency", concurrency},
                                        {"threads", parallel.threads},
                                        {"wait_policy", parallel.wait_policy},
                                        {"wait_policy_source", parallel.wait_policy_source},
                                        {"spin_count", parallel.spin_count},
                                        {"eigen_version", info.eigen_version},
                                        {"hdf5_version", info.hdf5_version}};
    out << doc.dump(2) << "\n";
    return 0;
  }
  out << "spsph " << info.spsph_version << " (" << info.build_type << ", " << info.compiler << ")\n"
      << "  compiled for    " << info.cpu_target << "\n"
      << "  SIMD lanes      " << info.simd_lanes
      << (info.simd_lanes > 1 ? " (the Standard SPH stage loop and the Stress-Particle node loop's viscosity, " +
                                    std::to_string(info.simd_lanes) + " nodes at a time)"
                              : std::string(" (scalar loops)"))
      << "\n"
      << "  Kokkos          " << info.kokkos_version << "\n"
      << "  Kokkos backends " << join(info.kokkos_backends, ", ") << "\n"
      << "  running on      " << info.default_backend << ", concurrency " << concurrency << "\n"
      << "  parallel        " << parallel_description() << "\n"
      << "  Eigen           " << info.eigen_version << "\n"
      << "  HDF5            " << info.hdf5_version << "\n";
  return 0;
}

}  // namespace spsph::app
