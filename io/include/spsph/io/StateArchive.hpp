#pragma once
// The state of a run as named arrays, for checkpoints: one interface that both saves and restores,
// so each class lists its state once (archive_state(StateArchive&)) and the two directions cannot
// drift apart. The file format lives behind it (CheckpointFile.hpp: HDF5); Kokkos Views are
// archived by the helpers of solver/StateArchiveViews.hpp.
//
// Names are paths ("phase0/nodes/position"); arrays are row-major (rows x columns) on the host.
// Restoring checks that a stored array has exactly the shape of the one it fills: a checkpoint
// restores into a simulation set up from the same case, so every particle count is known.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace spsph::io {

/// A checkpoint that does not fit the run it is restored into (other case, other particle counts).
class CheckpointMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StateArchive {
 public:
  virtual ~StateArchive() = default;
  /// true while restoring (arrays are read into the arguments), false while saving.
  virtual bool restoring() const = 0;
  /// Saves or restores `values` (rows x columns, row-major). Restoring sets `values` to the stored
  /// array; it throws CheckpointMismatch if the name is missing or the shape differs from
  /// rows x columns.
  virtual void doubles(const std::string& name, std::vector<double>& values, std::size_t rows, std::size_t columns) = 0;
  virtual void integers(const std::string& name, std::vector<std::int64_t>& values, std::size_t rows,
                        std::size_t columns) = 0;
};

/// Saves or restores one number (a counter, a time).
template <class Number>
void archive_value(StateArchive& archive, const std::string& name, Number& value) {
  if constexpr (std::is_floating_point_v<Number>) {
    std::vector<double> values{static_cast<double>(value)};
    archive.doubles(name, values, 1, 1);
    value = static_cast<Number>(values[0]);
  } else {
    static_assert(std::is_integral_v<Number>, "archive_value: a floating-point or integer number");
    std::vector<std::int64_t> values{static_cast<std::int64_t>(value)};
    archive.integers(name, values, 1, 1);
    value = static_cast<Number>(values[0]);
  }
}

/// Saves or restores a host vector of doubles whose length is not known before restoring (a
/// time series): its length is stored beside it.
inline void archive_series(StateArchive& archive, const std::string& name, std::vector<double>& values) {
  auto length = static_cast<std::int64_t>(values.size());
  archive_value(archive, name + "_length", length);
  if (length < 0) throw CheckpointMismatch("checkpoint: " + name + " has a negative length");
  values.resize(static_cast<std::size_t>(length));
  archive.doubles(name, values, values.size(), 1);
}

}  // namespace spsph::io
