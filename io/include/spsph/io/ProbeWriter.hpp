#pragma once
// probes.csv: time series of scalar probes. Header "time,<name1>,<name2>,...", then one row per
// sample; values with 17 significant digits (they read back to the same double), "nan"/"inf"/"-inf"
// for non-finite values. Written to "<file>.partial" and renamed by close().

#include <spsph/io/AtomicFile.hpp>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace spsph::io {

class ProbeWriter {
 public:
  /// Opens `<file>.partial` and writes the header. Names containing ',', '"' or line breaks are
  /// quoted as in RFC 4180. Throws std::runtime_error if the file cannot be opened.
  ProbeWriter(const std::filesystem::path& file, const std::vector<std::string>& names);
  /// Continues a restarted run: starts `<file>.partial` with the header and the first `rows` rows
  /// of `previous` (a run's final file, or its .partial when the run never finished; it may be
  /// `file` itself). Throws CheckpointMismatch if `previous` has another header or fewer rows.
  ProbeWriter(const std::filesystem::path& file, const std::vector<std::string>& names,
              const std::filesystem::path& previous, std::size_t rows);
  ProbeWriter(const ProbeWriter&) = delete;
  ProbeWriter& operator=(const ProbeWriter&) = delete;
  /// Not closed: removes the .partial file (an existing final file is untouched).
  ~ProbeWriter();

  /// One row. Throws std::runtime_error if values.size() != names.size() (nothing is written) or
  /// on a write error. Each row is flushed, so the .partial file can be watched during a run.
  void write(double time, const std::vector<double>& values);
  /// Flushes, closes and renames to the final name. Idempotent.
  void close();

  std::filesystem::path path() const { return file_.final_path(); }  // final name
  std::size_t rows() const { return rows_; }

 private:
  /// Starts the temporary with `contents` (the header and `rows` rows).
  ProbeWriter(const std::filesystem::path& file, const std::vector<std::string>& names, const std::string& contents,
              std::size_t rows);

  AtomicFile file_;  // before out_: the stream is closed before the temporary is removed
  std::ofstream out_;
  std::size_t columns_ = 0;
  std::size_t rows_ = 0;
  bool closed_ = false;
};

/// `value` with 17 significant digits ("%.17g"), independent of the C locale.
std::string format_double_17(double value);

}  // namespace spsph::io
