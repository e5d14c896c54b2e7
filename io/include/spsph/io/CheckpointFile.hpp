#pragma once
// checkpoint.h5: the complete state of a run at the end of a step, for `spsph run --restart`.
//
// HDF5 layout:
//   /                     attributes spsph_checkpoint_format (int32), spsph_version, case_source,
//                         case_text, case_overrides (one per line) (strings), dim (int32),
//                         steps (int64), time (double)
//   /state/<name>         one dataset per StateArchive entry (double or int64, rows x columns);
//                         names are paths: /state/phase0/nodes/position, /state/clock/steps, ...
//
// Written as checkpoint.h5.partial and renamed when complete; the checkpoint it replaces becomes
// checkpoint.previous.h5, so the last two survive a crash while the next one is being written.

#include <spsph/io/StateArchive.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace spsph::io {

/// Bumped whenever the layout or the meaning of a stored array changes: older files are refused.
// 2: a Stress-Particle phase keeps two Verlet skins (node_list_skin/, transfer_list_skin/).
constexpr int checkpoint_format = 2;

/// Not a checkpoint spsph can read (missing, not HDF5, another format, a damaged file).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a checkpoint says about itself.
struct CheckpointInfo {
  int format = checkpoint_format;
  std::string spsph_version;
  std::string case_source;                  // the case file's path, or "<bundled>/NAME.toml"
  std::string case_text;                    // the case file as it was read
  std::vector<std::string> case_overrides;  // --set key=value, in order
  int dim = 0;
  std::int64_t steps = 0;
  double time = 0;
};

/// "checkpoint.previous.h5" beside `checkpoint`.
std::filesystem::path previous_checkpoint_path(const std::filesystem::path& checkpoint);

/// Saves a StateArchive into `<final>.partial`; commit() makes it the checkpoint.
class CheckpointWriter final : public StateArchive {
 public:
  CheckpointWriter(const std::filesystem::path& final_path, const CheckpointInfo& info);
  ~CheckpointWriter() override;  // uncommitted: the .partial file is removed
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  bool restoring() const override { return false; }
  void doubles(const std::string& name, std::vector<double>& values, std::size_t rows, std::size_t columns) override;
  void integers(const std::string& name, std::vector<std::int64_t>& values, std::size_t rows,
                std::size_t columns) override;
  /// Closes the file, keeps the checkpoint it replaces as checkpoint.previous.h5 and renames the
  /// new one into place. Throws std::runtime_error (naming the file) on failure.
  void commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Restores a StateArchive from a checkpoint.
class CheckpointReader final : public StateArchive {
 public:
  /// Throws CheckpointError if `path` is not a readable checkpoint of this format.
  explicit CheckpointReader(const std::filesystem::path& path);
  ~CheckpointReader() override;
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;

  const CheckpointInfo& info() const;
  const std::filesystem::path& path() const;
  bool restoring() const override { return true; }
  void doubles(const std::string& name, std::vector<double>& values, std::size_t rows, std::size_t columns) override;
  void integers(const std::string& name, std::vector<std::int64_t>& values, std::size_t rows,
                std::size_t columns) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace spsph::io
