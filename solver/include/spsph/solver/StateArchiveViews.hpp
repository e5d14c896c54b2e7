#pragma once
// Kokkos Views and particle sets in a checkpoint (io/StateArchive.hpp): copied through the host,
// row-major, exactly (doubles as doubles, integers as int64).

#include <spsph/core/NodeSet.hpp>
#include <spsph/core/StressPointSet.hpp>
#include <spsph/io/StateArchive.hpp>

#include <Kokkos_Core.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace spsph {

using io::archive_value;
using io::CheckpointMismatch;
using io::StateArchive;

namespace detail {

template <class View>
constexpr std::size_t view_columns(const View& view) {
  static_assert(View::rank == 1 || View::rank == 2, "archive_view: rank-1 or rank-2 Views only");
  if constexpr (View::rank == 1)
    return 1;
  else
    return view.extent(1);
}

/// Element k of row i of a rank-1 or rank-2 host View.
template <class HostView>
auto& view_element(const HostView& view, std::size_t i, std::size_t k) {
  if constexpr (HostView::rank == 1) {
    (void)k;
    return view(i);
  } else {
    return view(i, k);
  }
}

template <class View, class Values>
void archive_view_as(StateArchive& archive, const std::string& name, const View& view, Values& values,
                     void (StateArchive::*entry)(const std::string&, Values&, std::size_t, std::size_t)) {
  using Element = typename Values::value_type;
  const std::size_t rows = view.extent(0), columns = view_columns(view);
  auto host = Kokkos::create_mirror_view(Kokkos::HostSpace(), view);
  if (!archive.restoring()) {
    Kokkos::deep_copy(host, view);
    values.resize(rows * columns);
    for (std::size_t i = 0; i < rows; ++i)
      for (std::size_t k = 0; k < columns; ++k)
        values[i * columns + k] = static_cast<Element>(view_element(host, i, k));
  }
  (archive.*entry)(name, values, rows, columns);
  if (archive.restoring()) {
    using Target = std::remove_reference_t<decltype(view_element(host, 0, 0))>;
    for (std::size_t i = 0; i < rows; ++i)
      for (std::size_t k = 0; k < columns; ++k) view_element(host, i, k) = static_cast<Target>(values[i * columns + k]);
    Kokkos::deep_copy(view, host);
  }
}

}  // namespace detail

/// Saves or restores a rank-1 or rank-2 View of floating-point or integer values (any layout,
/// any memory space; exact: doubles as doubles, integers as int64).
template <class View>
void archive_view(StateArchive& archive, const std::string& name, const View& view) {
  using Value = typename View::non_const_value_type;
  if constexpr (std::is_floating_point_v<Value>) {
    std::vector<double> values;
    detail::archive_view_as(archive, name, view, values, &StateArchive::doubles);
  } else {
    static_assert(std::is_integral_v<Value>, "archive_view: floating-point or integer Views only");
    std::vector<std::int64_t> values;
    detail::archive_view_as(archive, name, view, values, &StateArchive::integers);
  }
}

/// Checkpoints of a node set: the fields a run changes (flags and groups are fixed by the set-up).
template <int Dim, class MemorySpace>
void archive_state(StateArchive& archive, const std::string& prefix, const NodeSet<Dim, MemorySpace>& nodes) {
  archive_view(archive, prefix + "position", nodes.position);
  archive_view(archive, prefix + "velocity", nodes.velocity);
  archive_view(archive, prefix + "mass", nodes.mass);
  archive_view(archive, prefix + "density", nodes.density);
}

/// Checkpoints of a stress-point set: the fields a run changes (owners are fixed by the set-up).
template <int Dim, class MemorySpace>
void archive_state(StateArchive& archive, const std::string& prefix, const StressPointSet<Dim, MemorySpace>& points) {
  archive_view(archive, prefix + "position", points.position);
  archive_view(archive, prefix + "velocity", points.velocity);
  archive_view(archive, prefix + "stress", points.stress);
  archive_view(archive, prefix + "plastic_strain", points.plastic_strain);
  archive_view(archive, prefix + "mass", points.mass);
  archive_view(archive, prefix + "density", points.density);
}

}  // namespace spsph
