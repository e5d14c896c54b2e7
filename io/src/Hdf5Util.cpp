#include "Hdf5Util.hpp"

#include <stdexcept>

namespace spsph::io::detail {

namespace fs = std::filesystem;

namespace {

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

}  // namespace

namespace {

/// The operating system's reason from an HDF5 error stack ("... error message = 'File too
/// large' ..." from a failed write), or "" when the failure was HDF5's own.
std::string system_reason(const std::string& stack) {
  const std::string key = "error message = '";
  const auto start = stack.find(key);
  if (start == std::string::npos) return {};
  const auto end = stack.find('\'', start + key.size());
  return end == std::string::npos ? std::string() : stack.substr(start + key.size(), end - start - key.size());
}

}  // namespace

[[noreturn]] void fail(const fs::path& file, const std::string& what) {
  const std::string stack = error_stack();
  // A full disk or a file-size limit: the system's reason says it all, the stack would bury it.
  if (const std::string reason = system_reason(stack); !reason.empty())
    throw std::runtime_error("cannot write '" + file.string() + "' (" + what + "): " + reason);
  throw std::runtime_error("HDF5 error in '" + file.string() + "' while " + what +
                           (stack.empty() ? std::string() : " (" + stack + ")"));
}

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

bool has_attribute(hid_t object, const char* name) { return H5Aexists(object, name) > 0; }

std::string read_string_attribute(hid_t object, const char* name, const fs::path& file) {
  const std::string what = std::string("reading attribute '") + name + "'";
  if (!has_attribute(object, name)) throw std::runtime_error("'" + file.string() + "' has no attribute '" + name + "'");
  Handle attr = checked(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, file, what);
  Handle type = checked(H5Aget_type(attr.get()), H5Tclose, file, what);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
    throw std::runtime_error("'" + file.string() + "': attribute '" + name + "' is not a fixed-length string");
  std::string value(H5Tget_size(type.get()), '\0');
  check(H5Aread(attr.get(), type.get(), value.data()), file, what);
  if (const auto end = value.find('\0'); end != std::string::npos) value.resize(end);
  return value;
}

void read_scalar_attribute(hid_t object, const char* name, hid_t mem_type, void* value, const fs::path& file) {
  const std::string what = std::string("reading attribute '") + name + "'";
  if (!has_attribute(object, name)) throw std::runtime_error("'" + file.string() + "' has no attribute '" + name + "'");
  Handle attr = checked(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, file, what);
  check(H5Aread(attr.get(), mem_type, value), file, what);
}

bool path_exists(hid_t file, const std::string& path) {
  for (std::size_t pos = path.find('/', 1); pos != std::string::npos; pos = path.find('/', pos + 1))
    if (H5Lexists(file, path.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
  return H5Lexists(file, path.c_str(), H5P_DEFAULT) > 0;
}

}  // namespace spsph::io::detail
