#pragma once
// HDF5 plumbing for FrameWriter, private to spsph::io: identifiers owned by Handle, failures turned
// into std::runtime_error carrying HDF5's error stack, scalar attributes.

#include <hdf5.h>

#include <filesystem>
#include <string>

namespace spsph::io::detail {

/// Throws std::runtime_error naming `file`, what was being done and the HDF5 error stack.
[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what);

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

/// `id` owned, or `fail` when it is negative.
Handle checked(hid_t id, Handle::Closer closer, const std::filesystem::path& file, const std::string& what);
/// `fail` when `status` is negative.
void check(herr_t status, const std::filesystem::path& file, const std::string& what);

void write_string_attribute(hid_t object, const char* name, const std::string& value,
                            const std::filesystem::path& file);
void write_scalar_attribute(hid_t object, const char* name, hid_t file_type, hid_t mem_type, const void* value,
                            const std::filesystem::path& file);

/// Whether `object` has the attribute.
bool has_attribute(hid_t object, const char* name);
/// A fixed-length string attribute as written by write_string_attribute; `fail`s if it is missing
/// or of another type.
std::string read_string_attribute(hid_t object, const char* name, const std::filesystem::path& file);
/// A scalar attribute read as `mem_type` into `value`; `fail`s if it is missing.
void read_scalar_attribute(hid_t object, const char* name, hid_t mem_type, void* value,
                           const std::filesystem::path& file);
/// Whether every link on the way to `path` (absolute) exists (H5Lexists fails on a missing parent).
bool path_exists(hid_t file, const std::string& path);

}  // namespace spsph::io::detail
