// How a stored field appears in the XDMF index, chosen by what ParaView 5.11's XDMF Reader (VTK's
// vtkXdmfReader, the reader the README points to) makes of it:
// - a Vector of 2 stored components is read as 3 with z = 0 (the reader pads 2D vectors itself), so
//   it is referenced as stored; a Vector of 1 component is misread (its values taken as one
//   3-component tuple), so it is shown as JOIN(x, 0, 0);
// - a 6-component array gets ParaView's symmetric-tensor component names XX, YY, ZZ, XY, YZ, XZ
//   (a 4-component one only 0..3, and a Tensor6 is expanded to 9 unnamed components), so the
//   stress is shown as a 6-column Matrix in that order, missing components as zeros.

#include "FrameWriterDetail.hpp"

#include <spsph/core/StressLayout.hpp>

#include <algorithm>
#include <stdexcept>

namespace spsph::io::detail {

namespace {

// ParaView's (and VTK's) order of a symmetric tensor's 6 components.
constexpr const char* kTensorComponentNames = "xx yy zz xy yz xz";

/// The stored StressLayout<Dim> column of each of xx, yy, zz, xy, yz, xz (kZeroColumn: not stored,
/// zero in that dimension).
template <int Dim>
std::vector<int> stress_as_symmetric_tensor();

template <>
std::vector<int> stress_as_symmetric_tensor<1>() {
  using S = StressLayout<1>;
  return {S::xx, S::yy, S::zz, kZeroColumn, kZeroColumn, kZeroColumn};
}
template <>
std::vector<int> stress_as_symmetric_tensor<2>() {
  using S = StressLayout<2>;
  return {S::xx, S::yy, S::zz, S::xy, kZeroColumn, kZeroColumn};
}
template <>
std::vector<int> stress_as_symmetric_tensor<3>() {
  using S = StressLayout<3>;
  return {S::xx, S::yy, S::zz, S::xy, S::yz, S::xz};
}

std::vector<int> stress_columns(int dim) {
  std::vector<int> columns = dim == 1   ? stress_as_symmetric_tensor<1>()
                             : dim == 2 ? stress_as_symmetric_tensor<2>()
                                        : stress_as_symmetric_tensor<3>();
  // Stored in exactly this order (3D): reference the dataset as it is.
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] != static_cast<int>(c)) return columns;
  }
  return {};
}

/// A Vector of `components` (1..3) stored components.
Presentation vector(int components) {
  if (components == 1) return {"Vector", {0, kZeroColumn, kZeroColumn}, ""};
  return {"Vector", {}, ""};
}

}  // namespace

bool DataView::uses_zeros() const { return std::find(columns.begin(), columns.end(), kZeroColumn) != columns.end(); }

bool SetIndex::uses_zeros() const {
  for (const DataView& view : geometry) {
    if (view.uses_zeros()) return true;
  }
  for (const AttributeIndex& attribute : attributes) {
    if (attribute.view.uses_zeros()) return true;
  }
  return false;
}

int stress_components(int dim) {
  switch (dim) {
    case 1:
      return StressLayout<1>::count;
    case 2:
      return StressLayout<2>::count;
    case 3:
      return StressLayout<3>::count;
    default:
      throw std::logic_error("stress_components: dim = " + std::to_string(dim));
  }
}

Presentation present(const FieldBlock& field, int dim) {
  if (field.name == "stress") return {"Matrix", stress_columns(dim), kTensorComponentNames};
  switch (field.kind) {
    case FieldKind::Vector:
      return vector(field.components);
    case FieldKind::Components:
      return {field.components == 1 ? "Scalar" : "Matrix", {}, ""};
    case FieldKind::Auto:
      break;
  }
  if (field.components == 1) return {"Scalar", {}, ""};
  if (field.components == 3 || (dim == 2 && field.components == 2)) return vector(field.components);
  if (field.components == 9) return {"Tensor", {}, ""};
  // Matrix: ParaView's XDMF Reader loads it as one array with this many components.
  return {"Matrix", {}, ""};
}

}  // namespace spsph::io::detail
