#include "FrameWriterDetail.hpp"

#include <limits>
#include <set>
#include <stdexcept>

namespace spsph::io::detail {

namespace {

// Names become HDF5 link names and XDMF text: no '/' (path separator), no ':' (XDMF separates the
// file name from the dataset path with it), no control characters (not representable in XML 1.0).
bool valid_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (const char c : name) {
    if (c == '/' || c == ':' || static_cast<unsigned char>(c) < 0x20) return false;
  }
  return true;
}

}  // namespace

void validate_frame(const std::vector<ParticleFrame>& sets) {
  const std::string where = "FrameWriter::write_frame: ";
  std::set<std::string> set_names;
  for (const ParticleFrame& set : sets) {
    if (!valid_name(set.set)) {
      throw std::runtime_error(where + "invalid set name '" + set.set +
                               "' (must be non-empty, without '/', ':' or control characters)");
    }
    if (!set_names.insert(set.set).second) throw std::runtime_error(where + "set '" + set.set + "' given twice");
    const std::string in_set = where + "set '" + set.set + "': ";
    if (set.dim < 1 || set.dim > 3) {
      throw std::runtime_error(in_set + "dim = " + std::to_string(set.dim) + ", expected 1, 2 or 3");
    }
    std::set<std::string> field_names;
    bool has_position = false;
    for (const FieldBlock& field : set.fields) {
      if (!valid_name(field.name)) {
        throw std::runtime_error(in_set + "invalid field name '" + field.name +
                                 "' (must be non-empty, without '/', ':' or control characters)");
      }
      if (!field_names.insert(field.name).second) {
        throw std::runtime_error(in_set + "field '" + field.name + "' given twice");
      }
      const std::string in_field = in_set + "field '" + field.name + "': ";
      if (field.components < 1) {
        throw std::runtime_error(in_field + "components = " + std::to_string(field.components) + ", expected >= 1");
      }
      const auto components = static_cast<std::size_t>(field.components);
      if (set.count > std::numeric_limits<std::size_t>::max() / components) {
        throw std::runtime_error(in_field + "count * components overflows");
      }
      if (field.values.size() != set.count * components) {
        throw std::runtime_error(in_field + std::to_string(field.values.size()) +
                                 " values, expected count * components = " + std::to_string(set.count) + " * " +
                                 std::to_string(field.components) + " = " + std::to_string(set.count * components));
      }
      if (field.name == "position") {
        has_position = true;
        if (field.components != set.dim) {
          throw std::runtime_error(in_field + std::to_string(field.components) +
                                   " components, expected dim = " + std::to_string(set.dim));
        }
      } else if (field.name == "stress" && field.components != stress_components(set.dim)) {
        throw std::runtime_error(in_field + std::to_string(field.components) + " components, expected " +
                                 std::to_string(stress_components(set.dim)) + " in " + std::to_string(set.dim) +
                                 "D (StressLayout)");
      } else if (field.kind == FieldKind::Vector && field.components > 3) {
        throw std::runtime_error(in_field + "a Vector field has at most 3 components, got " +
                                 std::to_string(field.components));
      }
    }
    if (!has_position) throw std::runtime_error(in_set + "no field 'position'");
  }
}

}  // namespace spsph::io::detail
