// Output frames of a simulation's particle sets, and its kinetic energy.

#include "HostCopy.hpp"
#include "RunOutput.hpp"

#include <spsph/core/StressLayout.hpp>
#include <spsph/kernels/DeterministicSum.hpp>

#include <string>
#include <utility>

namespace spsph::setup {

namespace {

/// The set's non-empty fields among position, velocity, displacement, stress, plastic strain,
/// density and pore pressure, in that order.
template <int Dim>
io::ParticleFrame particle_frame(const std::string& set, const ParticleFieldViews<Dim, MS>& f) {
  io::ParticleFrame frame;
  frame.set = set;
  frame.dim = Dim;
  frame.count = f.size();
  frame.fields.push_back({"position", Dim, flatten(f.position), io::FieldKind::Vector});
  frame.fields.push_back({"velocity", Dim, flatten(f.velocity), io::FieldKind::Vector});
  if (f.displacement.extent(0) > 0)
    frame.fields.push_back({"displacement", Dim, flatten(f.displacement), io::FieldKind::Vector});
  frame.fields.push_back({"stress", StressLayout<Dim>::count, flatten(f.stress), io::FieldKind::Components});
  if (f.plastic_strain.extent(0) > 0)
    frame.fields.push_back({"plastic_strain", 1, flatten(f.plastic_strain), io::FieldKind::Auto});
  if (f.density.extent(0) > 0) frame.fields.push_back({"density", 1, flatten(f.density), io::FieldKind::Auto});
  if (f.pressure.extent(0) > 0) frame.fields.push_back({"pressure", 1, flatten(f.pressure), io::FieldKind::Auto});
  return frame;
}

}  // namespace

template <int Dim>
std::vector<io::ParticleFrame> frames_of(Simulation<Dim, MS>& simulation, const std::vector<std::string>& phase_names) {
  std::vector<io::ParticleFrame> frames;
  for (std::size_t p = 0; p < simulation.phase_count(); ++p) {
    const auto& phase = simulation.phase_output(p);
    const std::string prefix = p == 0 ? "" : "phase" + std::to_string(p) + "_";
    frames.push_back(particle_frame<Dim>(prefix + "nodes", phase.node_fields()));
    const auto points = phase.stress_point_fields();
    if (points.size() > 0) frames.push_back(particle_frame<Dim>(prefix + "stress_points", points));
    if (p < phase_names.size())
      for (std::size_t f = frames.size() - (points.size() > 0 ? 2 : 1); f < frames.size(); ++f)
        frames[f].phase = phase_names[p];
  }
  // The dummy nodes behind the walls (fixed; written with every frame so each frame is complete),
  // less those of walls already removed (a lock gate: their masses are zero from then on).
  if (simulation.walls().active()) {
    const auto& dummies = simulation.walls().dummies();
    const std::vector<double> position = flatten(dummies.position), distance = flatten(dummies.wall_distance),
                              mass = flatten(dummies.mass);
    std::vector<double> kept_position, kept_distance;
    for (std::size_t k = 0; k < mass.size(); ++k) {
      if (mass[k] == 0) continue;
      kept_position.insert(kept_position.end(), position.begin() + Dim * k, position.begin() + Dim * (k + 1));
      kept_distance.push_back(distance[k]);
    }
    io::ParticleFrame frame;
    frame.set = "dummy_nodes";
    frame.dim = Dim;
    frame.count = kept_distance.size();
    frame.fields.push_back({"position", Dim, std::move(kept_position), io::FieldKind::Vector});
    frame.fields.push_back({"wall_distance", 1, std::move(kept_distance), io::FieldKind::Auto});
    frames.push_back(std::move(frame));
  }
  return frames;
}

template <int Dim>
double kinetic_energy(Simulation<Dim, MS>& simulation, std::size_t phase) {
  const auto nodes = simulation.phase_output(phase).node_fields();
  const auto velocity = nodes.velocity;
  const auto mass = nodes.mass;
  return deterministic_sum(
      Exec(), "spsph::kinetic_energy", velocity.extent(0), KOKKOS_LAMBDA(const std::size_t i) {
        double u2 = 0;
        for (int d = 0; d < Dim; ++d) u2 += velocity(i, d) * velocity(i, d);
        return 0.5 * mass(i) * u2;
      });
}

template std::vector<io::ParticleFrame> frames_of<1>(Simulation<1, MS>&, const std::vector<std::string>&);
template std::vector<io::ParticleFrame> frames_of<2>(Simulation<2, MS>&, const std::vector<std::string>&);
template std::vector<io::ParticleFrame> frames_of<3>(Simulation<3, MS>&, const std::vector<std::string>&);
template double kinetic_energy<1>(Simulation<1, MS>&, std::size_t);
template double kinetic_energy<2>(Simulation<2, MS>&, std::size_t);
template double kinetic_energy<3>(Simulation<3, MS>&, std::size_t);

}  // namespace spsph::setup
