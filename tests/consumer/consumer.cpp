#include <spsph/core/BuildInfo.hpp>
#include <spsph/core/Lattice.hpp>
#include <spsph/io/ParticleRender.hpp>
#include <spsph/io/SummaryWriter.hpp>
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
  // spsph::io: a picture (cairo) and a summary read back (nlohmann-json), both compiled into it.
  spsph::io::RenderInput picture;
  picture.x = {0.0, 1.0};
  picture.y = {0.0, 0.0};
  picture.value = {0.0, 1.0};
  const bool png_ok = spsph::io::render_particles(picture, {}).png().compare(1, 3, "PNG") == 0;
  spsph::io::RunSummary summary;
  summary.final_time = 0.1;
  const bool json_ok = spsph::io::parse_summary_json(spsph::io::summary_json(summary)).final_time == 0.1;
  std::printf("spsph::io: PNG %s, summary.json %s\n", png_ok ? "ok" : "wrong", json_ok ? "ok" : "wrong");
  return list.num_pairs() == expected && png_ok && json_ok ? 0 : 1;
}
