#pragma once
// Particle frames: one HDF5 file with every frame, plus an XDMF 3 index that ParaView opens as a
// time series of point clouds. Both appear under their final names only when close() succeeds.
//
// HDF5 layout (every dataset double, shape (count, components), particle-major):
//   /                                 attribute "spsph_format" = "1" (string)
//   /frames/<k>/                      k = 000000, 000001, ...; attributes "time" (double), "step" (int64)
//   /frames/<k>/<set>/                attribute "dim" (int32)
//   /frames/<k>/<set>/<field>         one dataset per FieldBlock, including "position" (count, dim)
//   /xdmf/...                         helper data for the XDMF index only (not field data):
//     /xdmf/connectivity/<count>      int64 0..count-1, the Polyvertex connectivity (one per count)
//     /xdmf/frames/<k>/<set>/<field>  (count, 3) zero-padded copies of 1D positions and of vectors
//                                     with fewer than 3 components (ParaView needs XYZ vectors)
//
// XDMF: a Temporal collection of frames; each frame a Spatial collection with one Uniform grid per
// set: Polyvertex topology, Geometry XY (2D, position as stored), XYZ (3D) or XYZ from the padded
// copy (1D); per field one node-centred Attribute (see FieldKind). Sets with no particles are left
// out of the index (XDMF readers reject empty grids) but are still stored in HDF5.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace spsph::io {

/// How a field is presented in the XDMF index (the HDF5 data is the same either way).
enum class FieldKind {
  Auto,        // 1 -> Scalar; 3, or `dim` in 2D -> Vector; 9 -> Tensor; otherwise Matrix
  Vector,      // 1..3 components, zero-padded to a 3-component Vector
  Components,  // 1 -> Scalar, otherwise Matrix: components are not a spatial vector (e.g. Voigt stress)
};

struct FieldBlock {
  std::string name;
  int components = 1;
  std::vector<double> values;  // particle-major: count * components
  FieldKind kind = FieldKind::Auto;
};

struct ParticleFrame {
  std::string set;  // group name: non-empty, no '/' or ':', not "." or ".."
  int dim = 2;      // 1, 2 or 3
  std::size_t count = 0;
  std::vector<FieldBlock> fields;  // must contain "position" with `dim` components
};

class FrameWriter {
 public:
  /// Creates `directory` if needed and opens `<stem>.h5.partial` there (truncating a stale one).
  explicit FrameWriter(const std::filesystem::path& directory, const std::string& stem = "output");
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;
  FrameWriter(FrameWriter&&) noexcept;
  FrameWriter& operator=(FrameWriter&&) noexcept;
  /// Not closed: closes the HDF5 file and deletes the .partial files (final files are untouched).
  ~FrameWriter();

  /// Appends one frame. All sets are validated before anything is written; throws
  /// std::runtime_error naming the set and field on inconsistent input, or on HDF5 failure (the
  /// frame is then not recorded and the writer stays usable).
  void write_frame(long step, double time, const std::vector<ParticleFrame>& sets);

  /// Flushes and closes the HDF5 file, writes the XDMF index, then renames `<stem>.h5.partial` and
  /// `<stem>.xmf.partial` to their final names (the .xmf last: its presence marks a complete
  /// output). Idempotent; throws std::runtime_error on failure.
  void close();

  std::filesystem::path h5_path() const;    // final name, `<directory>/<stem>.h5`
  std::filesystem::path xdmf_path() const;  // final name, `<directory>/<stem>.xmf`
  std::size_t frames() const;               // frames written so far
  bool closed() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace spsph::io
