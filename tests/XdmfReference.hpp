#pragma once
// A minimal XDMF reader for tests: the XML element tree of an .xmf file and the values of its
// DataItems (Format HDF and XML, ItemType HyperSlab and Function JOIN), evaluated by the XDMF 3
// rules against the HDF5 file — independently of how FrameWriter composes them. Handles what
// well-formed XDMF uses (elements, attributes, text, <?...?> and <!...> skipped); no entities
// other than the five XML ones.

#include <hdf5.h>

#include <cctype>
#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace spsph::test::xdmf {

struct Element {
  std::string tag;
  std::map<std::string, std::string> attributes;
  std::string text;  // character data directly inside, trimmed
  std::vector<Element> children;

  std::string attribute(const std::string& name) const {
    const auto it = attributes.find(name);
    return it == attributes.end() ? std::string() : it->second;
  }
  std::vector<const Element*> all(const std::string& child_tag) const {
    std::vector<const Element*> out;
    for (const Element& c : children) {
      if (c.tag == child_tag) out.push_back(&c);
    }
    return out;
  }
  const Element& one(const std::string& child_tag) const {
    const auto found = all(child_tag);
    if (found.size() != 1)
      throw std::runtime_error("<" + tag + "> has " + std::to_string(found.size()) + " <" + child_tag + ">");
    return *found.front();
  }
};

namespace detail {

inline std::string unescape(const std::string& s) {
  static const std::pair<const char*, char> entities[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    bool replaced = false;
    if (s[i] == '&') {
      for (const auto& [entity, c] : entities) {
        const std::string e(entity);
        if (s.compare(i, e.size(), e) == 0) {
          out += c, i += e.size(), replaced = true;
          break;
        }
      }
      if (!replaced) throw std::runtime_error("unknown entity at " + s.substr(i, 8));
    } else {
      out += s[i++];
    }
  }
  return out;
}

inline std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}

  Element document() {
    skip_prolog();
    Element root = element();
    skip_space();
    if (i_ != s_.size()) throw std::runtime_error("text after the root element");
    return root;
  }

 private:
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void skip_prolog() {
    while (true) {
      skip_space();
      if (s_.compare(i_, 2, "<?") == 0 || s_.compare(i_, 2, "<!") == 0) {
        i_ = s_.find('>', i_);
        if (i_ == std::string::npos) throw std::runtime_error("unterminated prolog");
        ++i_;
      } else {
        return;
      }
    }
  }
  std::string name() {
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' || s_[i_] == ':')) ++i_;
    if (i_ == start) throw std::runtime_error("expected a name at " + std::to_string(i_));
    return s_.substr(start, i_ - start);
  }
  Element element() {
    if (s_[i_] != '<') throw std::runtime_error("expected < at " + std::to_string(i_));
    ++i_;
    Element e;
    e.tag = name();
    while (true) {
      skip_space();
      if (s_.compare(i_, 2, "/>") == 0) return i_ += 2, e;
      if (s_[i_] == '>') break;
      const std::string key = name();
      skip_space();
      if (s_[i_] != '=') throw std::runtime_error("expected = after " + key);
      ++i_;
      skip_space();
      const char quote = s_[i_++];
      const std::size_t end = s_.find(quote, i_);
      if ((quote != '"' && quote != '\'') || end == std::string::npos) throw std::runtime_error("bad value of " + key);
      if (!e.attributes.emplace(key, unescape(s_.substr(i_, end - i_))).second)
        throw std::runtime_error("attribute " + key + " twice in <" + e.tag + ">");
      i_ = end + 1;
    }
    ++i_;  // '>'
    std::string text;
    while (true) {
      const std::size_t lt = s_.find('<', i_);
      if (lt == std::string::npos) throw std::runtime_error("<" + e.tag + "> not closed");
      text += s_.substr(i_, lt - i_);
      i_ = lt;
      if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        const std::string closing = name();
        if (closing != e.tag) throw std::runtime_error("<" + e.tag + "> closed by </" + closing + ">");
        skip_space();
        if (s_[i_++] != '>') throw std::runtime_error("bad </" + closing);
        e.text = trim(unescape(text));
        return e;
      }
      e.children.push_back(element());
    }
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

}  // namespace detail

inline Element parse(const std::string& text) { return detail::Parser(text).document(); }

/// A 2D array of values, row-major (a 1D DataItem has columns = 1).
struct Values {
  std::size_t rows = 0;
  std::size_t columns = 0;
  std::vector<double> data;
  double at(std::size_t r, std::size_t c) const { return data.at(r * columns + c); }
};

namespace detail {

inline std::vector<std::size_t> dimensions(const Element& item) {
  std::istringstream in(item.attribute("Dimensions"));
  std::vector<std::size_t> dims;
  for (std::size_t d; in >> d;) dims.push_back(d);
  if (dims.empty() || dims.size() > 2)
    throw std::runtime_error("DataItem Dimensions '" + item.attribute("Dimensions") + "'");
  return dims;
}

inline Values shaped(const Element& item, std::vector<double> data) {
  const std::vector<std::size_t> dims = dimensions(item);
  Values v{dims[0], dims.size() == 2 ? dims[1] : 1, std::move(data)};
  if (v.data.size() != v.rows * v.columns)
    throw std::runtime_error("DataItem of Dimensions '" + item.attribute("Dimensions") + "' holds " +
                             std::to_string(v.data.size()) + " values");
  return v;
}

inline std::vector<double> read_hdf5(const std::filesystem::path& file, const std::string& dataset) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + file.string());
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  if (d < 0) {
    H5Fclose(f);
    throw std::runtime_error(file.string() + " has no dataset " + dataset);
  }
  const hid_t space = H5Dget_space(d);
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
  std::vector<double> values(n);
  const herr_t status = n > 0 ? H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) : 0;
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  if (status < 0) throw std::runtime_error("cannot read " + dataset);
  return values;
}

}  // namespace detail

/// The values of a DataItem; HDF references ("file.h5:/path") are read relative to `directory`.
inline Values evaluate(const Element& item, const std::filesystem::path& directory) {
  if (item.tag != "DataItem") throw std::runtime_error("<" + item.tag + "> is not a DataItem");
  const std::string type = item.attribute("ItemType");
  if (type.empty() || type == "Uniform") {
    const std::string format = item.attribute("Format");
    if (format == "XML") {
      std::istringstream in(item.text);
      std::vector<double> data;
      for (double x; in >> x;) data.push_back(x);
      return detail::shaped(item, data);
    }
    if (format != "HDF") throw std::runtime_error("DataItem Format '" + format + "'");
    const std::size_t colon = item.text.find(':');
    if (colon == std::string::npos) throw std::runtime_error("HDF reference without ':' " + item.text);
    return detail::shaped(item, detail::read_hdf5(directory / item.text.substr(0, colon), item.text.substr(colon + 1)));
  }
  if (type == "HyperSlab") {
    // First child: start, stride and count per dimension (3 x rank); second: the source.
    if (item.children.size() != 2) throw std::runtime_error("HyperSlab needs 2 DataItems");
    const Values slab = evaluate(item.children[0], directory);
    const Values source = evaluate(item.children[1], directory);
    if (slab.rows != 3 || slab.columns != 2) throw std::runtime_error("HyperSlab selection is not 3 x 2");
    const auto start_r = static_cast<std::size_t>(slab.at(0, 0)), start_c = static_cast<std::size_t>(slab.at(0, 1));
    const auto stride_r = static_cast<std::size_t>(slab.at(1, 0)), stride_c = static_cast<std::size_t>(slab.at(1, 1));
    const auto count_r = static_cast<std::size_t>(slab.at(2, 0)), count_c = static_cast<std::size_t>(slab.at(2, 1));
    std::vector<double> data;
    for (std::size_t r = 0; r < count_r; ++r)
      for (std::size_t c = 0; c < count_c; ++c)
        data.push_back(source.at(start_r + r * stride_r, start_c + c * stride_c));
    return detail::shaped(item, data);
  }
  if (type == "Function") {
    // JOIN($0, ..., $k): the arguments side by side, row by row.
    const std::string function = item.attribute("Function");
    if (function.rfind("JOIN(", 0) != 0) throw std::runtime_error("Function '" + function + "'");
    std::vector<Values> arguments;
    for (const Element& child : item.children) arguments.push_back(evaluate(child, directory));
    std::istringstream in(function.substr(5));
    std::vector<std::size_t> order;
    for (std::string token; std::getline(in, token, ',');) {
      const std::size_t dollar = token.find('$');
      if (dollar == std::string::npos) throw std::runtime_error("JOIN argument '" + token + "'");
      order.push_back(std::stoul(token.substr(dollar + 1)));
    }
    const std::size_t rows = arguments.empty() ? 0 : arguments.front().rows;
    std::vector<double> data;
    for (std::size_t r = 0; r < rows; ++r) {
      for (const std::size_t a : order) {
        const Values& arg = arguments.at(a);
        if (arg.rows != rows) throw std::runtime_error("JOIN of arguments with different row counts");
        for (std::size_t c = 0; c < arg.columns; ++c) data.push_back(arg.at(r, c));
      }
    }
    return detail::shaped(item, data);
  }
  throw std::runtime_error("DataItem ItemType '" + type + "'");
}

}  // namespace spsph::test::xdmf
