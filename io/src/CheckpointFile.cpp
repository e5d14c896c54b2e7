#include "Hdf5Util.hpp"

#include <spsph/io/AtomicFile.hpp>
#include <spsph/io/CheckpointFile.hpp>

#include <sstream>
#include <system_error>

namespace spsph::io {

namespace fs = std::filesystem;
using detail::check;
using detail::checked;
using detail::Handle;

namespace {

std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  return text;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string dataset_path(const std::string& name) { return "/state/" + name; }

/// HDF5 type of a value type written by the archive.
template <class T>
hid_t native_type() {
  if constexpr (std::is_same_v<T, double>)
    return H5T_NATIVE_DOUBLE;
  else
    return H5T_NATIVE_INT64;
}

template <class T>
hid_t file_type() {
  if constexpr (std::is_same_v<T, double>)
    return H5T_IEEE_F64LE;
  else
    return H5T_STD_I64LE;
}

}  // namespace

fs::path previous_checkpoint_path(const fs::path& checkpoint) {
  return checkpoint.parent_path() / (checkpoint.stem().string() + ".previous" + checkpoint.extension().string());
}

// ---- writer -------------------------------------------------------------------------------------

struct CheckpointWriter::Impl {
  AtomicFile file;
  Handle h5, link_properties;
  bool committed = false;

  template <class T>
  void write(const std::string& name, const std::vector<T>& values, std::size_t rows, std::size_t columns) {
    const fs::path& path = file.temp_path();
    const std::string what = "writing " + name;
    if (values.size() != rows * columns) throw std::logic_error("CheckpointWriter: " + name + " has the wrong size");
    const hsize_t dims[2] = {rows, columns};
    Handle space = checked(H5Screate_simple(2, dims, nullptr), H5Sclose, path, what);
    Handle set = checked(H5Dcreate2(h5.get(), dataset_path(name).c_str(), file_type<T>(), space.get(),
                                    link_properties.get(), H5P_DEFAULT, H5P_DEFAULT),
                         H5Dclose, path, what);
    if (!values.empty())
      check(H5Dwrite(set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), path, what);
  }
};

CheckpointWriter::CheckpointWriter(const fs::path& final_path, const CheckpointInfo& info)
    : impl_(std::make_unique<Impl>()) {
  detail::QuietErrors quiet;
  impl_->file = AtomicFile(final_path);
  const fs::path& path = impl_->file.temp_path();
  impl_->h5 = checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, path,
                      "creating the checkpoint");
  impl_->link_properties = checked(H5Pcreate(H5P_LINK_CREATE), H5Pclose, path, "creating link properties");
  check(H5Pset_create_intermediate_group(impl_->link_properties.get(), 1), path, "creating link properties");
  const hid_t root = impl_->h5.get();
  const std::int32_t format = info.format, dim = info.dim;
  const std::int64_t steps = info.steps;
  detail::write_scalar_attribute(root, "spsph_checkpoint_format", H5T_STD_I32LE, H5T_NATIVE_INT32, &format, path);
  detail::write_string_attribute(root, "spsph_version", info.spsph_version, path);
  detail::write_string_attribute(root, "case_source", info.case_source, path);
  detail::write_string_attribute(root, "case_text", info.case_text, path);
  detail::write_string_attribute(root, "case_overrides", join_lines(info.case_overrides), path);
  detail::write_scalar_attribute(root, "dim", H5T_STD_I32LE, H5T_NATIVE_INT32, &dim, path);
  detail::write_scalar_attribute(root, "steps", H5T_STD_I64LE, H5T_NATIVE_INT64, &steps, path);
  detail::write_scalar_attribute(root, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &info.time, path);
}

CheckpointWriter::~CheckpointWriter() = default;  // Impl: the HDF5 file closes, then AtomicFile discards

void CheckpointWriter::doubles(const std::string& name, std::vector<double>& values, std::size_t rows,
                               std::size_t columns) {
  detail::QuietErrors quiet;
  impl_->write(name, values, rows, columns);
}

void CheckpointWriter::integers(const std::string& name, std::vector<std::int64_t>& values, std::size_t rows,
                                std::size_t columns) {
  detail::QuietErrors quiet;
  impl_->write(name, values, rows, columns);
}

void CheckpointWriter::commit() {
  detail::QuietErrors quiet;
  const fs::path& path = impl_->file.temp_path();
  check(H5Fflush(impl_->h5.get(), H5F_SCOPE_GLOBAL), path, "flushing the checkpoint");
  impl_->link_properties.reset();
  if (impl_->h5.reset() < 0) detail::fail(path, "closing the checkpoint");
  const fs::path& final_path = impl_->file.final_path();
  std::error_code ec;
  if (fs::exists(final_path, ec)) {
    fs::rename(final_path, previous_checkpoint_path(final_path), ec);
    if (ec)
      throw std::runtime_error("cannot keep the previous checkpoint '" + final_path.string() + "': " + ec.message());
  }
  impl_->file.commit();
}

// ---- reader -------------------------------------------------------------------------------------

struct CheckpointReader::Impl {
  fs::path path;
  Handle h5;
  CheckpointInfo info;

  [[noreturn]] void refuse(const std::string& problem) const {
    throw CheckpointError("'" + path.string() + "' " + problem);
  }

  std::string string_attribute(const char* name) const {
    if (!detail::has_attribute(h5.get(), name))
      refuse(std::string("is not an spsph checkpoint (no attribute '") + name + "')");
    return detail::read_string_attribute(h5.get(), name, path);
  }

  template <class T>
  T number_attribute(const char* name, hid_t mem_type) const {
    if (!detail::has_attribute(h5.get(), name))
      refuse(std::string("is not an spsph checkpoint (no attribute '") + name + "')");
    T value{};
    detail::read_scalar_attribute(h5.get(), name, mem_type, &value, path);
    return value;
  }

  template <class T>
  void read(const std::string& name, std::vector<T>& values, std::size_t rows, std::size_t columns) const {
    const std::string where = dataset_path(name), what = "reading " + name;
    if (!detail::path_exists(h5.get(), where))
      throw CheckpointMismatch("the checkpoint has no " + name + " (it was written by a run of another set-up)");
    Handle set = checked(H5Dopen2(h5.get(), where.c_str(), H5P_DEFAULT), H5Dclose, path, what);
    Handle space = checked(H5Dget_space(set.get()), H5Sclose, path, what);
    hsize_t dims[2] = {0, 0};
    if (H5Sget_simple_extent_ndims(space.get()) != 2) refuse("has a damaged dataset " + name);
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    if (dims[0] != rows || dims[1] != columns)
      throw CheckpointMismatch("the checkpoint's " + name + " has " + std::to_string(dims[0]) + " x " +
                               std::to_string(dims[1]) + " values where this run has " + std::to_string(rows) + " x " +
                               std::to_string(columns) + " (another case or set-up)");
    values.resize(rows * columns);
    if (!values.empty())
      check(H5Dread(set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), path, what);
  }
};

CheckpointReader::CheckpointReader(const fs::path& path) : impl_(std::make_unique<Impl>()) {
  detail::QuietErrors quiet;
  impl_->path = path;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) impl_->refuse("does not exist (or is not a file)");
  if (H5Fis_hdf5(path.c_str()) <= 0) impl_->refuse("is not an HDF5 file");
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) impl_->refuse("cannot be opened (damaged?)");
  impl_->h5 = Handle(id, H5Fclose);
  auto& info = impl_->info;
  if (!detail::has_attribute(impl_->h5.get(), "spsph_checkpoint_format")) impl_->refuse("is not an spsph checkpoint");
  info.format = impl_->number_attribute<std::int32_t>("spsph_checkpoint_format", H5T_NATIVE_INT32);
  info.spsph_version = impl_->string_attribute("spsph_version");
  if (info.format != checkpoint_format)
    impl_->refuse("has checkpoint format " + std::to_string(info.format) + " (written by spsph " + info.spsph_version +
                  "); this spsph reads format " + std::to_string(checkpoint_format));
  info.case_source = impl_->string_attribute("case_source");
  info.case_text = impl_->string_attribute("case_text");
  info.case_overrides = split_lines(impl_->string_attribute("case_overrides"));
  info.dim = impl_->number_attribute<std::int32_t>("dim", H5T_NATIVE_INT32);
  info.steps = impl_->number_attribute<std::int64_t>("steps", H5T_NATIVE_INT64);
  info.time = impl_->number_attribute<double>("time", H5T_NATIVE_DOUBLE);
}

CheckpointReader::~CheckpointReader() = default;

const CheckpointInfo& CheckpointReader::info() const { return impl_->info; }
const fs::path& CheckpointReader::path() const { return impl_->path; }

void CheckpointReader::doubles(const std::string& name, std::vector<double>& values, std::size_t rows,
                               std::size_t columns) {
  detail::QuietErrors quiet;
  impl_->read(name, values, rows, columns);
}

void CheckpointReader::integers(const std::string& name, std::vector<std::int64_t>& values, std::size_t rows,
                                std::size_t columns) {
  detail::QuietErrors quiet;
  impl_->read(name, values, rows, columns);
}

}  // namespace spsph::io
