#include <spsph/io/AtomicFile.hpp>
#include <spsph/io/FrameWriter.hpp>

#include <hdf5.h>

#include <charconv>
#include <cstdint>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace spsph::io {

namespace fs = std::filesystem;

namespace {

// ---- HDF5 plumbing ----------------------------------------------------------------------------

herr_t collect_error(unsigned /*n*/, const H5E_error2_t* err, void* client) {
  auto* out = static_cast<std::string*>(client);
  if (err != nullptr && err->desc != nullptr && *err->desc != '\0') {
    if (!out->empty()) *out += "; ";
    if (err->func_name != nullptr) *out += std::string(err->func_name) + ": ";
    for (const char* c = err->desc; *c != '\0'; ++c) *out += (*c == '\n' ? ' ' : *c);  // keep it one line
  }
  return 0;
}

// Must run right after the failing call: the next HDF5 call clears the stack.
std::string error_stack() {
  std::string text;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_error, &text);
  H5Eclear2(H5E_DEFAULT);
  return text;
}

[[noreturn]] void fail(const fs::path& file, const std::string& what) {
  const std::string stack = error_stack();
  throw std::runtime_error("HDF5 error in '" + file.string() + "' while " + what +
                           (stack.empty() ? std::string() : " (" + stack + ")"));
}

// HDF5 prints its error stack to stderr by default; we turn errors into exceptions instead.
class QuietErrors {
 public:
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

/// Owns one HDF5 identifier.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = other.id_;
      closer_ = other.closer_;
      other.id_ = -1;
    }
    return *this;
  }
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  herr_t reset() {
    herr_t status = 0;
    if (id_ >= 0 && closer_ != nullptr) status = closer_(id_);
    id_ = -1;
    return status;
  }

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

Handle checked(hid_t id, Handle::Closer closer, const fs::path& file, const std::string& what) {
  if (id < 0) fail(file, what);
  return Handle(id, closer);
}

void check(herr_t status, const fs::path& file, const std::string& what) {
  if (status < 0) fail(file, what);
}

void write_string_attribute(hid_t object, const char* name, const std::string& value, const fs::path& file) {
  const std::string what = std::string("writing attribute '") + name + "'";
  Handle type = checked(H5Tcopy(H5T_C_S1), H5Tclose, file, what);
  check(H5Tset_size(type.get(), value.size() + 1), file, what);
  check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), file, what);
  Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, file, what);
  Handle attr =
      checked(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, file, what);
  check(H5Awrite(attr.get(), type.get(), value.c_str()), file, what);
}

void write_scalar_attribute(hid_t object, const char* name, hid_t file_type, hid_t mem_type, const void* value,
                            const fs::path& file) {
  const std::string what = std::string("writing attribute '") + name + "'";
  Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, file, what);
  Handle attr =
      checked(H5Acreate2(object, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, file, what);
  check(H5Awrite(attr.get(), mem_type, value), file, what);
}

// ---- names and formatting ---------------------------------------------------------------------

// Names become HDF5 link names and XDMF text: no '/' (path separator), no ':' (XDMF separates the
// file name from the dataset path with it), no control characters (not representable in XML 1.0).
bool valid_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (const char c : name) {
    if (c == '/' || c == ':' || static_cast<unsigned char>(c) < 0x20) return false;
  }
  return true;
}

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

std::string frame_group_name(std::size_t index) {
  std::string digits = std::to_string(index);
  if (digits.size() < 6) digits.insert(0, 6 - digits.size(), '0');
  return digits;
}

// ---- XDMF presentation ------------------------------------------------------------------------

struct Presentation {
  const char* type;  // XDMF AttributeType
  bool pad;          // zero-pad to 3 components (stored under /xdmf/frames)
};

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

void validate(const std::vector<ParticleFrame>& sets) {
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
      } else if (field.kind == FieldKind::Vector && field.components > 3) {
        throw std::runtime_error(in_field + "a Vector field has at most 3 components, got " +
                                 std::to_string(field.components));
      }
    }
    if (!has_position) throw std::runtime_error(in_set + "no field 'position'");
  }
}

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

std::string connectivity_path(std::size_t count) { return "/xdmf/connectivity/" + std::to_string(count); }

}  // namespace

// ---- FrameWriter --------------------------------------------------------------------------------

struct FrameWriter::Impl {
  std::string stem;
  // Declared before the handles: members are destroyed in reverse, so HDF5 closes the file before
  // the temporaries are removed.
  AtomicFile h5;
  AtomicFile xmf;
  Handle file;
  Handle lcpl;  // link creation: make intermediate groups
  std::vector<FrameIndex> frames;
  std::set<std::size_t> connectivity;  // counts whose /xdmf/connectivity/<count> exists
  bool closed = false;

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    QuietErrors quiet;  // unwinding or abandoned: nothing to report, just release
    lcpl.reset();
    file.reset();
  }

  const fs::path& temp() const { return h5.temp_path(); }

  Handle create_group(const std::string& path) {
    return checked(H5Gcreate2(file.get(), path.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose, temp(),
                   "creating group '" + path + "'");
  }

  void write_dataset(const std::string& path, hid_t file_type, hid_t mem_type, const hsize_t* dims, int rank,
                     const void* data) {
    const std::string what = "writing dataset '" + path + "'";
    Handle space = checked(H5Screate_simple(rank, dims, nullptr), H5Sclose, temp(), what);
    Handle dataset =
        checked(H5Dcreate2(file.get(), path.c_str(), file_type, space.get(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT),
                H5Dclose, temp(), what);
    hsize_t elements = 1;
    for (int i = 0; i < rank; ++i) elements *= dims[i];
    if (elements > 0) check(H5Dwrite(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), temp(), what);
    check(dataset.reset(), temp(), what);
  }

  void write_matrix(const std::string& path, const std::vector<double>& values, std::size_t rows, int columns) {
    const hsize_t dims[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(columns)};
    write_dataset(path, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims, 2, values.data());
  }

  // Best effort removal of a half-written object, so a retry can reuse its name.
  void unlink_if_present(const std::string& path) {
    // H5Lexists fails (rather than returning false) when a parent is missing: test each prefix.
    std::string prefix;
    std::size_t start = 1;
    while (true) {
      const std::size_t slash = path.find('/', start);
      prefix = path.substr(0, slash);
      if (H5Lexists(file.get(), prefix.c_str(), H5P_DEFAULT) <= 0) return;
      if (slash == std::string::npos) break;
      start = slash + 1;
    }
    H5Ldelete(file.get(), path.c_str(), H5P_DEFAULT);
  }

  std::string xdmf() const;
};

FrameWriter::FrameWriter(const fs::path& directory, const std::string& stem) : impl_(std::make_unique<Impl>()) {
  if (stem.empty() || stem.find('/') != std::string::npos || stem.find(':') != std::string::npos) {
    throw std::runtime_error("FrameWriter: invalid file stem '" + stem + "'");
  }
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec)
    throw std::runtime_error("FrameWriter: cannot create directory '" + directory.string() + "': " + ec.message());
  impl_->stem = stem;
  impl_->h5 = AtomicFile(directory / (stem + ".h5"));
  impl_->xmf = AtomicFile(directory / (stem + ".xmf"));

  QuietErrors quiet;
  const fs::path& temp = impl_->temp();
  Handle fapl = checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, temp, "creating the file");
  // STRONG: closing the file also closes anything left open, so abandoning it cannot leak.
  check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG), temp, "creating the file");
  impl_->file =
      checked(H5Fcreate(temp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose, temp, "creating the file");
  impl_->lcpl = checked(H5Pcreate(H5P_LINK_CREATE), H5Pclose, temp, "creating the file");
  check(H5Pset_create_intermediate_group(impl_->lcpl.get(), 1), temp, "creating the file");
  write_string_attribute(impl_->file.get(), "spsph_format", "1", temp);
  impl_->create_group("/frames");
}

FrameWriter::FrameWriter(FrameWriter&&) noexcept = default;
FrameWriter& FrameWriter::operator=(FrameWriter&&) noexcept = default;
FrameWriter::~FrameWriter() = default;  // Impl releases HDF5, then AtomicFile removes the temporaries

void FrameWriter::write_frame(long step, double time, const std::vector<ParticleFrame>& sets) {
  if (!impl_) throw std::runtime_error("FrameWriter::write_frame: moved-from writer");
  Impl& w = *impl_;
  if (w.closed) throw std::runtime_error("FrameWriter::write_frame: '" + w.h5.final_path().string() + "' is closed");
  validate(sets);

  QuietErrors quiet;
  FrameIndex index;
  index.step = step;
  index.time = time;
  index.group = frame_group_name(w.frames.size());
  const std::string frame_path = "/frames/" + index.group;
  const std::string aux_path = "/xdmf/frames/" + index.group;
  std::vector<std::size_t> new_counts;
  try {
    Handle frame = w.create_group(frame_path);
    const std::int64_t step64 = step;
    write_scalar_attribute(frame.get(), "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &time, w.temp());
    write_scalar_attribute(frame.get(), "step", H5T_STD_I64LE, H5T_NATIVE_INT64, &step64, w.temp());

    for (const ParticleFrame& set : sets) {
      const std::string set_path = frame_path + "/" + set.set;
      Handle group = w.create_group(set_path);
      const std::int32_t dim = set.dim;
      write_scalar_attribute(group.get(), "dim", H5T_STD_I32LE, H5T_NATIVE_INT32, &dim, w.temp());

      SetIndex set_index;
      set_index.name = set.set;
      set_index.count = set.count;
      for (const FieldBlock& field : set.fields) {
        const std::string path = set_path + "/" + field.name;
        w.write_matrix(path, field.values, set.count, field.components);
        const std::string padded_path = aux_path + "/" + set.set + "/" + field.name;
        if (field.name == "position") {
          if (set.dim == 1) {
            w.write_matrix(padded_path, pad_to_3(field.values, set.count, 1), set.count, 3);
            set_index.geometry = {padded_path, set.count, 3};
            set_index.geometry_type = "XYZ";
          } else {
            set_index.geometry = {path, set.count, set.dim};
            set_index.geometry_type = set.dim == 2 ? "XY" : "XYZ";
          }
          continue;
        }
        const Presentation p = present(field, set.dim);
        if (p.pad) {
          w.write_matrix(padded_path, pad_to_3(field.values, set.count, field.components), set.count, 3);
          set_index.attributes.push_back({field.name, p.type, {padded_path, set.count, 3}});
        } else {
          set_index.attributes.push_back({field.name, p.type, {path, set.count, field.components}});
        }
      }
      if (set.count > 0 && w.connectivity.count(set.count) == 0) {
        new_counts.push_back(set.count);
        std::vector<std::int64_t> ids(set.count);
        for (std::size_t i = 0; i < set.count; ++i) ids[i] = static_cast<std::int64_t>(i);
        const hsize_t dims[1] = {static_cast<hsize_t>(set.count)};
        w.write_dataset(connectivity_path(set.count), H5T_STD_I64LE, H5T_NATIVE_INT64, dims, 1, ids.data());
        w.connectivity.insert(set.count);
      }
      index.sets.push_back(std::move(set_index));
    }
    check(frame.reset(), w.temp(), "closing group '" + frame_path + "'");
    check(H5Fflush(w.file.get(), H5F_SCOPE_LOCAL), w.temp(), "flushing frame " + index.group);
  } catch (...) {
    // Unlink the half-written frame: it is not indexed, and the next frame reuses its name.
    w.unlink_if_present(frame_path);
    w.unlink_if_present(aux_path);
    for (const std::size_t count : new_counts) {
      w.unlink_if_present(connectivity_path(count));
      w.connectivity.erase(count);
    }
    H5Eclear2(H5E_DEFAULT);
    throw;
  }
  w.frames.push_back(std::move(index));
}

std::string FrameWriter::Impl::xdmf() const {
  const std::string h5_name = xml_escape(h5.final_path().filename().string());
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

void FrameWriter::close() {
  if (!impl_ || impl_->closed) return;
  Impl& w = *impl_;
  {
    QuietErrors quiet;
    check(H5Fflush(w.file.get(), H5F_SCOPE_GLOBAL), w.temp(), "flushing");
    check(w.lcpl.reset(), w.temp(), "closing");
    check(w.file.reset(), w.temp(), "closing");
  }
  {
    std::ofstream out(w.xmf.temp_path(), std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("FrameWriter: cannot open '" + w.xmf.temp_path().string() + "' for writing");
    out << w.xdmf();
    out.close();
    if (!out) throw std::runtime_error("FrameWriter: error writing '" + w.xmf.temp_path().string() + "'");
  }
  // The .xmf last: a reader that finds it also finds the complete .h5.
  w.h5.commit();
  w.xmf.commit();
  w.closed = true;
}

fs::path FrameWriter::h5_path() const { return impl_ ? impl_->h5.final_path() : fs::path(); }
fs::path FrameWriter::xdmf_path() const { return impl_ ? impl_->xmf.final_path() : fs::path(); }
std::size_t FrameWriter::frames() const { return impl_ ? impl_->frames.size() : 0; }
bool FrameWriter::closed() const { return !impl_ || impl_->closed; }

}  // namespace spsph::io
