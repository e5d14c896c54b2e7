#pragma once
// The Verlet-skin rule of every neighbour list, kept once: lists hold pairs up to
// (1 + skin) x support and are rebuilt only once some particle of any tracked set has moved more
// than skin x support / 2 since the last build (pairs beyond the support contribute exactly zero,
// so the skin changes no result). With positions fixed the skin is zero and lists are built once.

#include <spsph/core/Math.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/solver/StateArchiveViews.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace spsph {

template <int Dim, class MemorySpace>
class VerletSkin {
 public:
  using Vector = VectorField<Dim, MemorySpace>;

  VerletSkin() = default;
  /// `fraction` of the kernel support; `moving`: whether positions ever change (else no skin).
  VerletSkin(Real support, Real fraction, bool moving) : support_(support), skin_(moving ? fraction * support : 0) {}

  Real support() const { return support_; }
  Real skin() const { return skin_; }
  /// The radius lists are built with: support plus skin.
  Real radius() const { return support_ + skin_; }

  /// Whether the lists must be rebuilt: `force`, or a particle of the tracked `positions` (in the
  /// order they were recorded) moved more than half the skin since the last record().
  template <class ExecSpace, class... Positions>
  bool expired(const ExecSpace& exec, bool force, const Positions&... positions) const {
    if (force || reference_.size() != sizeof...(Positions)) return true;
    Real moved = 0;
    std::size_t k = 0;
    ((moved = math::max(moved, max_displacement(exec, positions, reference_[k++]))), ...);
    return 2 * moved > skin_;
  }

  /// After a rebuild: the positions the next displacements are measured from.
  template <class ExecSpace, class... Positions>
  void record(const ExecSpace& exec, const Positions&... positions) {
    if (reference_.size() != sizeof...(Positions)) {
      reference_.clear();
      (reference_.push_back(Vector("verlet_skin.position_at_build", positions.extent(0))), ...);
    }
    std::size_t k = 0;
    ((Kokkos::deep_copy(exec, reference_[k++], positions)), ...);
  }

  /// Checkpoints: the positions of the last build, which decide the next rebuild.
  void archive_state(StateArchive& archive, const std::string& prefix) {
    for (std::size_t k = 0; k < reference_.size(); ++k)
      archive_view(archive, prefix + "position_at_build_" + std::to_string(k), reference_[k]);
  }

  /// After restoring a checkpoint: the lists exactly as the interrupted run had them. `refresh(true)`
  /// runs with every tracked set moved back to its positions of the last build (so the lists are
  /// rebuilt from the same positions, in the same order), then `refresh(false)` at the current
  /// positions (pair data). `positions` are the tracked sets, in the order they were recorded.
  template <class ExecSpace, class Refresh, class... Positions>
  void rebuild_as_recorded(const ExecSpace& exec, Refresh&& refresh, const Positions&... positions) {
    if (reference_.size() != sizeof...(Positions))
      throw std::logic_error("VerletSkin::rebuild_as_recorded: the lists were never built");
    std::vector<Vector> current;
    ((current.push_back(Vector("verlet_skin.current_position", positions.extent(0))),
      Kokkos::deep_copy(exec, current.back(), positions)),
     ...);
    std::size_t k = 0;
    ((Kokkos::deep_copy(exec, positions, reference_[k++])), ...);
    refresh(true);
    k = 0;
    ((Kokkos::deep_copy(exec, positions, current[k++])), ...);
    refresh(false);
  }

 private:
  Real support_ = 0, skin_ = 0;
  std::vector<Vector> reference_;
};

}  // namespace spsph
