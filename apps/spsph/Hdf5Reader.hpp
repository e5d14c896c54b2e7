#pragma once
// Reading a run's HDF5 output (io/FrameWriter.hpp layout) for the commands that open one
// (`spsph render`, `spsph compare`): groups, attributes and (count, components) datasets as
// doubles. Every failure is an Hdf5InputError (bad input: exit code 2), with HDF5's own error stack
// kept off stderr.

#include <hdf5.h>

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace spsph::app {

/// The file or what it holds is not what the command needs.
struct Hdf5InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// HDF5 prints its error stack to stderr by default; the command reports its own errors instead.
class QuietHdf5Errors {
 public:
  QuietHdf5Errors() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  QuietHdf5Errors(const QuietHdf5Errors&) = delete;
  QuietHdf5Errors& operator=(const QuietHdf5Errors&) = delete;
  ~QuietHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

class H5Reader {
 public:
  explicit H5Reader(std::string path) : path_(std::move(path)), file_(open(path_), H5Fclose) {}

  const std::string& path() const { return path_; }

  bool exists(const std::string& object) const {
    // Check each level: H5Lexists fails on a missing intermediate group.
    std::size_t at = 0;
    while (true) {
      at = object.find('/', at + 1);
      const std::string prefix = object.substr(0, at);
      if (H5Lexists(file_.get(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
      if (at == std::string::npos) return true;
    }
  }

  bool is_group(const std::string& object) const {
    if (!exists(object)) return false;
    Handle o(H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT), H5Oclose);
    return o.valid() && H5Iget_type(o.get()) == H5I_GROUP;
  }

  /// Names of the members of a group, in name order.
  std::vector<std::string> members(const std::string& group) const {
    std::vector<std::string> names;
    Handle g(H5Gopen2(file_.get(), group.c_str(), H5P_DEFAULT), H5Gclose);
    if (!g.valid()) throw Hdf5InputError("'" + path_ + "' has no group " + group);
    hsize_t index = 0;
    H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, &index, collect_name, &names);
    std::sort(names.begin(), names.end());
    return names;
  }

  /// Paths of every dataset below `group` (recursively), in name order.
  std::vector<std::string> datasets(const std::string& group) const {
    std::vector<std::string> out;
    for (const auto& name : members(group)) {
      const std::string path = (group == "/" ? "" : group) + "/" + name;
      if (is_group(path)) {
        const auto below = datasets(path);
        out.insert(out.end(), below.begin(), below.end());
      } else {
        Handle o(H5Oopen(file_.get(), path.c_str(), H5P_DEFAULT), H5Oclose);
        if (o.valid() && H5Iget_type(o.get()) == H5I_DATASET) out.push_back(path);
      }
    }
    return out;
  }

  double double_attribute(const std::string& object, const char* name) const {
    Handle a(H5Aopen_by_name(file_.get(), object.c_str(), name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    double value = 0;
    if (!a.valid() || H5Aread(a.get(), H5T_NATIVE_DOUBLE, &value) < 0)
      throw Hdf5InputError("'" + path_ + "': cannot read attribute '" + name + "' of " + object);
    return value;
  }

  /// A string attribute, or `fallback` when the object has none.
  std::string string_attribute(const std::string& object, const char* name, const std::string& fallback) const {
    if (H5Aexists_by_name(file_.get(), object.c_str(), name, H5P_DEFAULT) <= 0) return fallback;
    Handle a(H5Aopen_by_name(file_.get(), object.c_str(), name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    Handle type(a.valid() ? H5Aget_type(a.get()) : -1, H5Tclose);
    if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0) return fallback;
    std::string value(H5Tget_size(type.get()), '\0');
    if (H5Aread(a.get(), type.get(), value.data()) < 0) return fallback;
    value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
    return value;
  }

  struct Dataset {
    std::size_t count = 0;
    int components = 1;
    std::vector<double> values;  // count * components, particle-major
  };

  Dataset read(const std::string& object) const {
    Handle d(H5Dopen2(file_.get(), object.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.valid()) throw Hdf5InputError("'" + path_ + "': " + object + " is not a dataset");
    Handle space(H5Dget_space(d.get()), H5Sclose);
    const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
    if (rank < 1 || rank > 2)
      throw Hdf5InputError("'" + path_ + "': " + object + " is not a (count, components) array");
    hsize_t dims[2] = {0, 1};
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    Dataset out;
    out.count = static_cast<std::size_t>(dims[0]);
    out.components = static_cast<int>(dims[1]);
    out.values.resize(out.count * static_cast<std::size_t>(out.components));
    if (!out.values.empty() &&
        H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data()) < 0)
      throw Hdf5InputError("'" + path_ + "': cannot read " + object);
    return out;
  }

 private:
  static hid_t open(const std::string& path) {
    if (H5Fis_hdf5(path.c_str()) <= 0) throw Hdf5InputError("'" + path + "' is not an HDF5 file");
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) throw Hdf5InputError("cannot open '" + path + "'");
    return f;
  }
  static herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* data) {
    static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  }

  std::string path_;
  Handle file_;
};

}  // namespace spsph::app
