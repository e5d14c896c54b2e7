#include <spsph/core/BuildInfo.hpp>
#include <spsph/core/Lattice.hpp>
#include <spsph/kernels/NeighbourList.hpp>

#include <cstdio>

int main(int argc, char* argv[]) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  spsph::LatticeBlock<2> block;
  block.count = {10, 10};
  block.spacing = 1;
  block.density = 1;
  const auto nodes = spsph::make_lattice_nodes<2>(block);
  const auto list =
      spsph::find_neighbours(spsph::DefaultExecSpace(), nodes.position, nodes.position, 1.5, spsph::SelfPairs::Exclude);
  // 10x10 lattice, radius 1.5 dx: 8 neighbours inside, 5 on edges, 3 at corners.
  const std::size_t expected = 8 * 64 + 5 * 32 + 3 * 4;
  std::printf("spsph %s consumer: %zu pairs (expected %zu)\n", spsph::build_info().spsph_version.c_str(),
              list.num_pairs(), expected);
  return list.num_pairs() == expected ? 0 : 1;
}
