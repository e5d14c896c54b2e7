#pragma once
// Particle frames: one HDF5 file with every frame, plus an XDMF 3 index that ParaView opens as a
// time series of point clouds. Both appear under their final names only when close() succeeds.
//
// HDF5 layout (every dataset double, shape (count, components), particle-major):
//   /                                 attribute "spsph_format" = "1" (string)
//   /frames/<k>/                      k = 000000, 000001, ...; attributes "time" (double), "step" (int64),
//                                     "sets" (the set names in order, one per line)
//   /frames/<k>/<set>/                attributes "dim" (int32), "fields" (field names in order, one per line)
//   /frames/<k>/<set>/<field>         one dataset per FieldBlock, including "position" (count, dim);
//                                     attribute "kind" (int32: the FieldKind)
//   /xdmf/...                         helper data for the XDMF index only, one per particle count:
//     /xdmf/connectivity/<count>      int64 0..count-1, the Polyvertex connectivity
//     /xdmf/zeros/<count>             (count, 1) zeros, the missing components of what the index
//                                     shows with 3 or 6 (1D coordinates and vectors, 1D/2D stress)
// Every field is stored once, as given: the index shows the padded forms ParaView needs by joining
// stored columns with the zeros (XDMF Function JOIN of HyperSlabs), not by storing copies.
//
// The field named "stress" is the stress in the component order of spsph/core/StressLayout.hpp
// (1D: xx, yy, zz; 2D: xx, yy, xy, zz; 3D: xx, yy, zz, xy, yz, xz) and must have that many
// components.
//
// XDMF: a Spatial collection (named after the stem) with one Temporal collection per set, named
// after the set, holding one Uniform grid per frame in which the set has particles: ParaView's
// XDMF Reader names each block after its Temporal collection, so block `nodes` is the nodes at
// every time step (Multiblock Inspector, ExtractBlock by name). Each grid: Polyvertex topology;
// Geometry XY (2D, position as stored), XYZ (3D) or X_Y_Z (1D: x as stored, y = z = 0); per field
// one node-centred Attribute (see FieldKind): the stress as a 6-column Matrix in ParaView's
// symmetric-tensor order xx, yy, zz, xy, yz, xz (ParaView names them XX ... XZ), a 2-component
// Vector as stored (the reader pads it to 3), a 1-component one joined with zeros. Sets with no
// particles in a frame are left out of that frame (XDMF readers reject empty grids) but are still
// stored in HDF5. Read with ParaView's "XDMF Reader" (ParaView 5.11's Xdmf3 readers skip the
// JOINed arrays and do not name the blocks).

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace spsph::io {

/// How a field is presented in the XDMF index (the HDF5 data is the same either way).
/// (A field named "stress" is always the stress tensor, whatever its kind; see above.)
enum class FieldKind {
  Auto,        // 1 -> Scalar; 3, or `dim` in 2D -> Vector; 9 -> Tensor; otherwise Matrix
  Vector,      // 1..3 components, shown as a 3-component Vector (missing components zero)
  Components,  // 1 -> Scalar, otherwise Matrix: components are not a spatial vector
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
  std::string phase;               // multi-phase runs: the phase's name, the set's "phase" attribute
};

class FrameWriter;

/// The frames writer of a restarted run: a new `<stem>.h5.partial` in `directory` holding the first
/// `frames` frames of `previous` (FrameWriter::copy_frames_from). `previous` may be the run's own
/// output in `directory`, final or still `.partial` (it is read before it is replaced).
FrameWriter continue_frames(const std::filesystem::path& directory, const std::string& stem,
                            const std::filesystem::path& previous, std::size_t frames);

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

  /// A restarted run: writes the first `frames` frames of `previous` (an earlier writer's
  /// `<stem>.h5`, or its `.partial` when that run never closed; it may be this writer's own final
  /// file) again, exactly as they were, before the frames that follow. Throws CheckpointMismatch
  /// if `previous` is missing or has fewer frames.
  void copy_frames_from(const std::filesystem::path& previous, std::size_t frames);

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
