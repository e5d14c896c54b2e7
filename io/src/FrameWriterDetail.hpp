#pragma once
// FrameWriter's pieces apart from HDF5 plumbing, private to spsph::io: the check of a frame's
// input (FrameValidate.cpp), how each field appears in the XDMF index (XdmfPresentation.cpp) and
// the index text itself (XdmfIndex.cpp).

#include <spsph/io/FrameWriter.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace spsph::io::detail {

/// Throws std::runtime_error naming the set and field on inconsistent input to
/// FrameWriter::write_frame; nothing is written before this passes.
void validate_frame(const std::vector<ParticleFrame>& sets);

// ---- XDMF presentation ------------------------------------------------------------------------

/// A column of zeros in DataView::columns (stored once per particle count, /xdmf/zeros/<count>).
constexpr int kZeroColumn = -1;

// A dataset in the HDF5 file.
struct DataRef {
  std::string path;
  std::size_t rows = 0;
  int columns = 1;
};

/// What one XDMF DataItem shows of a stored dataset: the dataset as stored (`columns` empty), or a
/// (rows, columns.size()) array joined column by column from it, kZeroColumn giving zeros. The XDMF
/// reader builds the joined array itself (Function JOIN of HyperSlabs), so nothing is stored twice.
struct DataView {
  DataRef data;
  std::vector<int> columns;
  bool uses_zeros() const;
};

struct Presentation {
  std::string type;             // XDMF AttributeType
  std::vector<int> columns;     // DataView::columns
  std::string component_names;  // written as <Information Name="components">; may be empty
};

/// How `field` of a `dim`-dimensional set appears in the XDMF index (see FieldKind, and
/// FrameWriter.hpp for the stress field).
Presentation present(const FieldBlock& field, int dim);

/// The number of components of the field named "stress" in `dim` dimensions (StressLayout<dim>).
int stress_components(int dim);

// What the XDMF index needs to know about what was written.
struct AttributeIndex {
  std::string name;
  std::string type;
  DataView view;
  std::string component_names;
};
struct SetIndex {
  std::string name;
  std::size_t count = 0;
  std::string geometry_type;  // XY, XYZ, or X_Y_Z (one view per coordinate)
  std::vector<DataView> geometry;
  std::vector<AttributeIndex> attributes;
  bool uses_zeros() const;
};
struct FrameIndex {
  long step = 0;
  double time = 0;
  std::string group;
  std::vector<SetIndex> sets;
};

std::string connectivity_path(std::size_t count);
std::string zeros_path(std::size_t count);

/// The XDMF 3 text indexing `frames` of the HDF5 file `h5_file` (a file name, relative to the
/// .xmf): a Spatial collection named `stem` holding, per particle set, a Temporal collection named
/// after the set with one Uniform grid (also named after the set) per frame in which the set has
/// particles. ParaView's XDMF Reader names each block after its Temporal collection, so a set keeps
/// its block name at every time step.
std::string xdmf_index(const std::string& stem, const std::string& h5_file, const std::vector<FrameIndex>& frames);

}  // namespace spsph::io::detail
