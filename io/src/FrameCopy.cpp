// Frames of an earlier run written again by a restarted one (FrameWriter::copy_frames_from): read
// back set by set and field by field in the order they were written, with their FieldKind, and
// passed to write_frame, so the file and its index come out as if the run had never stopped.

#include "Hdf5Util.hpp"

#include <spsph/io/AtomicFile.hpp>
#include <spsph/io/FrameWriter.hpp>
#include <spsph/io/StateArchive.hpp>

#include <sstream>
#include <system_error>

namespace spsph::io {

namespace fs = std::filesystem;
using detail::checked;
using detail::Handle;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string frame_name(std::size_t k) {
  std::string digits = std::to_string(k);
  return std::string(digits.size() < 6 ? 6 - digits.size() : 0, '0') + digits;
}

FieldBlock read_field(hid_t set, const std::string& name, std::size_t& count, const fs::path& file) {
  const std::string what = "reading field '" + name + "'";
  Handle dataset = checked(H5Dopen2(set, name.c_str(), H5P_DEFAULT), H5Dclose, file, what);
  Handle space = checked(H5Dget_space(dataset.get()), H5Sclose, file, what);
  hsize_t dims[2] = {0, 0};
  if (H5Sget_simple_extent_ndims(space.get()) != 2) throw CheckpointMismatch("'" + file.string() + "': " + what);
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  FieldBlock field;
  field.name = name;
  field.components = static_cast<int>(dims[1]);
  field.values.resize(dims[0] * dims[1]);
  if (!field.values.empty())
    detail::check(H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, field.values.data()), file,
                  what);
  std::int32_t kind = 0;
  detail::read_scalar_attribute(dataset.get(), "kind", H5T_NATIVE_INT32, &kind, file);
  field.kind = static_cast<FieldKind>(kind);
  count = dims[0];
  return field;
}

}  // namespace

void FrameWriter::copy_frames_from(const fs::path& previous, std::size_t frames) {
  detail::QuietErrors quiet;
  std::error_code ec;
  const fs::path source = fs::exists(previous, ec) ? previous : partial_path(previous);
  if (!fs::exists(source, ec) || H5Fis_hdf5(source.c_str()) <= 0)
    throw CheckpointMismatch("cannot continue the frames of '" + previous.string() + "': no such HDF5 file");
  Handle file = checked(H5Fopen(source.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, source, "opening");
  for (std::size_t k = 0; k < frames; ++k) {
    const std::string path = "/frames/" + frame_name(k);
    if (!detail::path_exists(file.get(), path))
      throw CheckpointMismatch("cannot continue '" + source.string() + "': it has " + std::to_string(k) +
                               " frames, the checkpoint was written after " + std::to_string(frames));
    Handle frame = checked(H5Gopen2(file.get(), path.c_str(), H5P_DEFAULT), H5Gclose, source, "opening " + path);
    double time = 0;
    std::int64_t step = 0;
    detail::read_scalar_attribute(frame.get(), "time", H5T_NATIVE_DOUBLE, &time, source);
    detail::read_scalar_attribute(frame.get(), "step", H5T_NATIVE_INT64, &step, source);
    std::vector<ParticleFrame> sets;
    for (const std::string& name : lines_of(detail::read_string_attribute(frame.get(), "sets", source))) {
      Handle group = checked(H5Gopen2(frame.get(), name.c_str(), H5P_DEFAULT), H5Gclose, source, "opening " + name);
      ParticleFrame set;
      set.set = name;
      std::int32_t dim = 0;
      detail::read_scalar_attribute(group.get(), "dim", H5T_NATIVE_INT32, &dim, source);
      set.dim = dim;
      for (const std::string& field : lines_of(detail::read_string_attribute(group.get(), "fields", source)))
        set.fields.push_back(read_field(group.get(), field, set.count, source));
      sets.push_back(std::move(set));
    }
    write_frame(static_cast<long>(step), time, sets);
  }
}

FrameWriter continue_frames(const fs::path& directory, const std::string& stem, const fs::path& previous,
                            std::size_t frames) {
  // The run's own unfinished output is about to be replaced by the new .partial: read it from
  // beside it instead, and drop it once copied.
  std::error_code ec;
  const fs::path own_partial = partial_path(directory / (stem + ".h5"));
  fs::path source = previous;
  fs::path set_aside;
  if (!fs::exists(previous, ec) && fs::exists(own_partial, ec) &&
      fs::equivalent(partial_path(previous), own_partial, ec)) {
    set_aside = directory / (stem + ".h5.restart-source");
    fs::rename(own_partial, set_aside, ec);
    if (ec) throw std::runtime_error("cannot set '" + own_partial.string() + "' aside: " + ec.message());
    source = set_aside;
  }
  FrameWriter writer(directory, stem);
  writer.copy_frames_from(source, frames);
  if (!set_aside.empty()) fs::remove(set_aside, ec);
  return writer;
}

}  // namespace spsph::io
