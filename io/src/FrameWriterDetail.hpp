#pragma once
// FrameWriter's pieces apart from HDF5 plumbing, private to spsph::io: the check of a frame's
// input (FrameValidate.cpp) and the XDMF index of what was written (XdmfIndex.cpp).

#include <spsph/io/FrameWriter.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace spsph::io::detail {

/// Throws std::runtime_error naming the set and field on inconsistent input to
/// FrameWriter::write_frame; nothing is written before this passes.
void validate_frame(const std::vector<ParticleFrame>& sets);

// ---- XDMF presentation ------------------------------------------------------------------------

struct Presentation {
  const char* type;  // XDMF AttributeType
  bool pad;          // zero-pad to 3 components (stored under /xdmf/frames)
};

Presentation present(const FieldBlock& field, int dim);

/// `count` rows of `components` values as `count` rows of 3, zero-padded.
std::vector<double> pad_to_3(const std::vector<double>& values, std::size_t count, int components);

// What the XDMF index needs to know about what was written.
struct DataRef {
  std::string path;  // dataset path in the HDF5 file
  std::size_t rows = 0;
  int columns = 1;
};
struct AttributeIndex {
  std::string name;
  std::string type;
  DataRef data;
};
struct SetIndex {
  std::string name;
  std::size_t count = 0;
  std::string geometry_type;
  DataRef geometry;
  std::vector<AttributeIndex> attributes;
};
struct FrameIndex {
  long step = 0;
  double time = 0;
  std::string group;
  std::vector<SetIndex> sets;
};

std::string connectivity_path(std::size_t count);

/// The XDMF 3 text indexing `frames` of the HDF5 file `h5_file` (a file name, relative to the
/// .xmf), as a Temporal collection named `stem`.
std::string xdmf_index(const std::string& stem, const std::string& h5_file, const std::vector<FrameIndex>& frames);

}  // namespace spsph::io::detail
