#include "FrameWriterDetail.hpp"

#include <charconv>
#include <sstream>

namespace spsph::io::detail {

namespace {

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Shortest text that reads back to the same double, independent of the C locale.
std::string format_double(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

}  // namespace

Presentation present(const FieldBlock& field, int dim) {
  switch (field.kind) {
    case FieldKind::Vector:
      return {"Vector", field.components != 3};
    case FieldKind::Components:
      return {field.components == 1 ? "Scalar" : "Matrix", false};
    case FieldKind::Auto:
      break;
  }
  if (field.components == 1) return {"Scalar", false};
  if (field.components == 3) return {"Vector", false};
  if (dim == 2 && field.components == 2) return {"Vector", true};
  if (field.components == 9) return {"Tensor", false};
  // Matrix: ParaView's XDMF 3 reader loads it as one array with this many components.
  return {"Matrix", false};
}

std::vector<double> pad_to_3(const std::vector<double>& values, std::size_t count, int components) {
  std::vector<double> padded(count * 3, 0.0);
  const auto c = static_cast<std::size_t>(components);
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t j = 0; j < c; ++j) padded[i * 3 + j] = values[i * c + j];
  }
  return padded;
}

std::string connectivity_path(std::size_t count) { return "/xdmf/connectivity/" + std::to_string(count); }

std::string xdmf_index(const std::string& stem, const std::string& h5_file, const std::vector<FrameIndex>& frames) {
  const std::string h5_name = xml_escape(h5_file);
  const auto data_item = [&](const DataRef& ref, const char* number_type, const std::string& indent,
                             bool matrix = true) {
    std::string dims = std::to_string(ref.rows);
    if (matrix) dims += " " + std::to_string(ref.columns);
    return indent + "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + number_type +
           "\" Precision=\"8\" Format=\"HDF\">" + h5_name + ":" + xml_escape(ref.path) + "</DataItem>\n";
  };

  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n"
    << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"3.0\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"" << xml_escape(stem) << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const FrameIndex& frame : frames) {
    const std::string time = format_double(frame.time);
    x << "      <Grid Name=\"frame_" << frame.group << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
      << "        <Time Value=\"" << time << "\" />\n"
      << "        <Information Name=\"step\" Value=\"" << frame.step << "\" />\n";
    for (const SetIndex& set : frame.sets) {
      if (set.count == 0) continue;  // readers reject empty grids; the set is still in the .h5
      const std::string n = std::to_string(set.count);
      x << "        <Grid Name=\"" << xml_escape(set.name) << "\" GridType=\"Uniform\">\n"
        << "          <Time Value=\"" << time << "\" />\n"
        << "          <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">\n"
        << data_item({connectivity_path(set.count), set.count, 1}, "Int", "            ", false)
        << "          </Topology>\n"
        << "          <Geometry GeometryType=\"" << set.geometry_type << "\">\n"
        << data_item(set.geometry, "Float", "            ") << "          </Geometry>\n";
      for (const AttributeIndex& attribute : set.attributes) {
        x << "          <Attribute Name=\"" << xml_escape(attribute.name) << "\" AttributeType=\"" << attribute.type
          << "\" Center=\"Node\">\n"
          << data_item(attribute.data, "Float", "            ") << "          </Attribute>\n";
      }
      x << "        </Grid>\n";
    }
    x << "      </Grid>\n";
  }
  x << "    </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";
  return x.str();
}

}  // namespace spsph::io::detail
