#pragma once
// Write-to-temporary-then-rename: an output file either appears complete under its final name or
// not at all, so an interrupted run never leaves something that looks like a finished result.
// The temporary is "<final>.partial" in the same directory, so the rename stays on one file
// system (and is atomic there). No fsync: this guards against interrupted processes, not power loss.

#include <filesystem>
#include <string_view>

namespace spsph::io {

/// "<final>.partial", next to `final_path`.
std::filesystem::path partial_path(const std::filesystem::path& final_path);

/// Owns the temporary for one output file. The caller writes `temp_path()` by any means (stream,
/// HDF5, ...), then calls `commit()`. Destroying an uncommitted AtomicFile removes the temporary;
/// an existing file under the final name is only ever replaced by `commit()`.
class AtomicFile {
 public:
  AtomicFile() = default;  // empty: owns nothing
  explicit AtomicFile(std::filesystem::path final_path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&& other) noexcept;
  ~AtomicFile();

  const std::filesystem::path& final_path() const { return final_; }
  const std::filesystem::path& temp_path() const { return temp_; }
  bool committed() const { return committed_; }

  /// Renames the temporary onto the final name (replacing it). Throws std::runtime_error if the
  /// temporary is missing or the rename fails; the temporary is then still owned (and removed).
  void commit();
  /// Removes the temporary now (no-op once committed). Never throws.
  void discard() noexcept;

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

/// Writes `contents` to `<path>.partial` and renames it onto `path`. Throws std::runtime_error
/// (naming the file) on failure, leaving neither file behind (a previous `path` is kept).
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace spsph::io
