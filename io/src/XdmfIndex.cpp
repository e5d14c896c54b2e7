// The text of the XDMF index: the layout is described at xdmf_index (FrameWriterDetail.hpp).

#include "FrameWriterDetail.hpp"

#include <algorithm>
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

std::string connectivity_path(std::size_t count) { return "/xdmf/connectivity/" + std::to_string(count); }
std::string zeros_path(std::size_t count) { return "/xdmf/zeros/" + std::to_string(count); }

namespace {

class XdmfText {
 public:
  explicit XdmfText(const std::string& h5_file) : h5_name_(xml_escape(h5_file)) {}

  void line(int depth, const std::string& text) {
    out_ << std::string(2 * static_cast<std::size_t>(depth), ' ') << text << '\n';
  }

  /// A stored dataset, as `rows` values (matrix = false) or `rows` x `columns`.
  void dataset(int depth, const DataRef& ref, const char* number_type, bool matrix = true) {
    std::string dims = std::to_string(ref.rows);
    if (matrix) dims += " " + std::to_string(ref.columns);
    line(depth, "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + number_type +
                    "\" Precision=\"8\" Format=\"HDF\">" + h5_name_ + ":" + xml_escape(ref.path) + "</DataItem>");
  }

  /// Column `column` of a stored dataset, or zeros, as a (rows, 1) item.
  void column(int depth, const DataRef& ref, int column) {
    if (column == kZeroColumn) return dataset(depth, {zeros_path(ref.rows), ref.rows, 1}, "Float");
    if (ref.columns == 1) return dataset(depth, ref, "Float");
    const std::string rows = std::to_string(ref.rows);
    line(depth, "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" + rows + " 1\" Type=\"HyperSlab\">");
    // start, stride and count of each dimension: rows 0.., column `column`.
    line(depth + 1, "<DataItem Dimensions=\"3 2\" NumberType=\"Int\" Format=\"XML\">0 " + std::to_string(column) +
                        " 1 1 " + rows + " 1</DataItem>");
    dataset(depth + 1, ref, "Float");
    line(depth, "</DataItem>");
  }

  void view(int depth, const DataView& v) {
    if (v.columns.empty()) return dataset(depth, v.data, "Float");
    if (v.columns.size() == 1) return column(depth, v.data, v.columns[0]);  // nothing to join
    std::string arguments;
    for (std::size_t i = 0; i < v.columns.size(); ++i) arguments += (i == 0 ? "$" : ", $") + std::to_string(i);
    line(depth, "<DataItem ItemType=\"Function\" Function=\"JOIN(" + arguments + ")\" Dimensions=\"" +
                    std::to_string(v.data.rows) + " " + std::to_string(v.columns.size()) + "\">");
    for (const int c : v.columns) column(depth + 1, v.data, c);
    line(depth, "</DataItem>");
  }

  std::string str() const { return out_.str(); }

 private:
  std::string h5_name_;
  std::ostringstream out_;
};

void write_grid(XdmfText& x, int depth, const FrameIndex& frame, const SetIndex& set) {
  const std::string time = format_double(frame.time);
  const std::string n = std::to_string(set.count);
  x.line(depth, "<Grid Name=\"" + xml_escape(set.name) + "\" GridType=\"Uniform\">");
  x.line(depth + 1, "<Time Value=\"" + time + "\" />");
  x.line(depth + 1, "<Information Name=\"step\" Value=\"" + std::to_string(frame.step) + "\" />");
  x.line(depth + 1, "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n + "\" NodesPerElement=\"1\">");
  x.dataset(depth + 2, {connectivity_path(set.count), set.count, 1}, "Int", false);
  x.line(depth + 1, "</Topology>");
  x.line(depth + 1, "<Geometry GeometryType=\"" + set.geometry_type + "\">");
  for (const DataView& coordinates : set.geometry) x.view(depth + 2, coordinates);
  x.line(depth + 1, "</Geometry>");
  for (const AttributeIndex& attribute : set.attributes) {
    x.line(depth + 1, "<Attribute Name=\"" + xml_escape(attribute.name) + "\" AttributeType=\"" + attribute.type +
                          "\" Center=\"Node\">");
    if (!attribute.component_names.empty())
      x.line(depth + 2, "<Information Name=\"components\" Value=\"" + attribute.component_names + "\" />");
    x.view(depth + 2, attribute.view);
    x.line(depth + 1, "</Attribute>");
  }
  x.line(depth, "</Grid>");
}

}  // namespace

std::string xdmf_index(const std::string& stem, const std::string& h5_file, const std::vector<FrameIndex>& frames) {
  // The sets in the order they first have particles (readers reject empty grids; an empty set is
  // still in the .h5).
  std::vector<std::string> set_names;
  for (const FrameIndex& frame : frames) {
    for (const SetIndex& set : frame.sets) {
      if (set.count > 0 && std::find(set_names.begin(), set_names.end(), set.name) == set_names.end())
        set_names.push_back(set.name);
    }
  }

  XdmfText x(h5_file);
  x.line(0, "<?xml version=\"1.0\" ?>");
  x.line(0, "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>");
  x.line(0, "<Xdmf Version=\"3.0\">");
  x.line(1, "<Domain>");
  x.line(2, "<Grid Name=\"" + xml_escape(stem) + "\" GridType=\"Collection\" CollectionType=\"Spatial\">");
  for (const std::string& name : set_names) {
    x.line(3, "<Grid Name=\"" + xml_escape(name) + "\" GridType=\"Collection\" CollectionType=\"Temporal\">");
    for (const FrameIndex& frame : frames) {
      for (const SetIndex& set : frame.sets) {
        if (set.name == name && set.count > 0) write_grid(x, 4, frame, set);
      }
    }
    x.line(3, "</Grid>");
  }
  x.line(2, "</Grid>");
  x.line(1, "</Domain>");
  x.line(0, "</Xdmf>");
  return x.str();
}

}  // namespace spsph::io::detail
