#include "FrameWriterDetail.hpp"
#include "Hdf5Util.hpp"

#include <spsph/io/AtomicFile.hpp>
#include <spsph/io/FrameWriter.hpp>

#include <hdf5.h>

#include <cstdint>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace spsph::io {

namespace fs = std::filesystem;
using detail::check;
using detail::checked;
using detail::connectivity_path;
using detail::DataView;
using detail::FrameIndex;
using detail::Handle;
using detail::kZeroColumn;
using detail::present;
using detail::Presentation;
using detail::QuietErrors;
using detail::SetIndex;
using detail::validate_frame;
using detail::write_scalar_attribute;
using detail::write_string_attribute;
using detail::xdmf_index;
using detail::zeros_path;

namespace {

std::string frame_group_name(std::size_t index) {
  std::string digits = std::to_string(index);
  if (digits.size() < 6) digits.insert(0, 6 - digits.size(), '0');
  return digits;
}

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
  std::set<std::size_t> zeros;         // counts whose /xdmf/zeros/<count> exists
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

  /// The FieldKind of a stored field, so that copy_frames_from can present it the same way.
  void write_field_kind(const std::string& path, FieldKind kind) {
    Handle dataset = checked(H5Dopen2(file.get(), path.c_str(), H5P_DEFAULT), H5Dclose, temp(), "opening " + path);
    const auto value = static_cast<std::int32_t>(kind);
    write_scalar_attribute(dataset.get(), "kind", H5T_STD_I32LE, H5T_NATIVE_INT32, &value, temp());
  }

  // Best effort removal of a half-written object, so a retry can reuse its name.
  void unlink_if_present(const std::string& path) {
    if (detail::path_exists(file.get(), path)) H5Ldelete(file.get(), path.c_str(), H5P_DEFAULT);
  }

  /// Helper data the index of a set with `count` particles refers to, written once per count:
  /// `path`, `count` values `fill(i)` of shape (count) (rank 1) or (count, 1) (rank 2), unless
  /// `written` has the count. A count newly written is added to `written` and to `new_counts`,
  /// which the caller unlinks should the frame fail.
  template <class T, class Fill>
  void write_helper_once(const std::string& path, std::size_t count, int rank, hid_t file_type, hid_t mem_type,
                         Fill fill, std::set<std::size_t>& written, std::vector<std::size_t>& new_counts) {
    if (count == 0 || written.count(count) > 0) return;
    new_counts.push_back(count);
    std::vector<T> values(count);
    for (std::size_t i = 0; i < count; ++i) values[i] = fill(i);
    const hsize_t dims[2] = {static_cast<hsize_t>(count), 1};
    write_dataset(path, file_type, mem_type, dims, rank, values.data());
    written.insert(count);
  }

  /// Writes one set of a frame (its group and datasets under `frame_path`) and the helper data its
  /// index needs (see write_helper_once). Returns what the index needs.
  SetIndex write_set(const ParticleFrame& set, const std::string& frame_path,
                     std::vector<std::size_t>& new_connectivity, std::vector<std::size_t>& new_zeros) {
    const std::string set_path = frame_path + "/" + set.set;
    Handle group = create_group(set_path);
    const std::int32_t dim = set.dim;
    write_scalar_attribute(group.get(), "dim", H5T_STD_I32LE, H5T_NATIVE_INT32, &dim, temp());
    std::string field_names;
    for (const FieldBlock& field : set.fields) field_names += field.name + "\n";
    write_string_attribute(group.get(), "fields", field_names, temp());
    if (!set.phase.empty()) write_string_attribute(group.get(), "phase", set.phase, temp());

    SetIndex set_index;
    set_index.name = set.set;
    set_index.count = set.count;
    for (const FieldBlock& field : set.fields) {
      const std::string path = set_path + "/" + field.name;
      write_matrix(path, field.values, set.count, field.components);
      write_field_kind(path, field.kind);
      const detail::DataRef stored{path, set.count, field.components};
      if (field.name == "position") {
        set_index.geometry_type = set.dim == 1 ? "X_Y_Z" : set.dim == 2 ? "XY" : "XYZ";
        set_index.geometry.push_back({stored, {}});
        // 1D: the x coordinates as stored, y and z zero.
        if (set.dim == 1) set_index.geometry.insert(set_index.geometry.end(), 2, DataView{stored, {kZeroColumn}});
        continue;
      }
      const Presentation p = present(field, set.dim);
      set_index.attributes.push_back({field.name, p.type, {stored, p.columns}, p.component_names});
    }
    write_helper_once<std::int64_t>(
        connectivity_path(set.count), set.count, 1, H5T_STD_I64LE, H5T_NATIVE_INT64,
        [](std::size_t i) { return static_cast<std::int64_t>(i); }, connectivity, new_connectivity);
    if (set_index.uses_zeros()) {
      write_helper_once<double>(
          zeros_path(set.count), set.count, 2, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, [](std::size_t) { return 0.0; },
          zeros, new_zeros);
    }
    return set_index;
  }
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
  validate_frame(sets);

  QuietErrors quiet;
  FrameIndex index;
  index.step = step;
  index.time = time;
  index.group = frame_group_name(w.frames.size());
  const std::string frame_path = "/frames/" + index.group;
  std::vector<std::size_t> new_connectivity, new_zeros;
  try {
    Handle frame = w.create_group(frame_path);
    const std::int64_t step64 = step;
    write_scalar_attribute(frame.get(), "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &time, w.temp());
    write_scalar_attribute(frame.get(), "step", H5T_STD_I64LE, H5T_NATIVE_INT64, &step64, w.temp());
    std::string set_names;
    for (const ParticleFrame& set : sets) set_names += set.set + "\n";
    write_string_attribute(frame.get(), "sets", set_names, w.temp());
    for (const ParticleFrame& set : sets)
      index.sets.push_back(w.write_set(set, frame_path, new_connectivity, new_zeros));
    check(frame.reset(), w.temp(), "closing group '" + frame_path + "'");
    check(H5Fflush(w.file.get(), H5F_SCOPE_LOCAL), w.temp(), "flushing frame " + index.group);
  } catch (...) {
    // Unlink the half-written frame: it is not indexed, and the next frame reuses its name.
    w.unlink_if_present(frame_path);
    for (const std::size_t count : new_connectivity) {
      w.unlink_if_present(connectivity_path(count));
      w.connectivity.erase(count);
    }
    for (const std::size_t count : new_zeros) {
      w.unlink_if_present(zeros_path(count));
      w.zeros.erase(count);
    }
    H5Eclear2(H5E_DEFAULT);
    throw;
  }
  w.frames.push_back(std::move(index));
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
    out << xdmf_index(w.stem, w.h5.final_path().filename().string(), w.frames);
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
