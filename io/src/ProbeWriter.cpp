#include <spsph/io/ProbeWriter.hpp>
#include <spsph/io/StateArchive.hpp>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace spsph::io {

namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string header_line(const std::vector<std::string>& names) {
  std::string header = "time";
  for (const std::string& name : names) header += "," + csv_field(name);
  return header + '\n';
}

/// The header and the first `rows` rows of `file` (or of its .partial, if only that exists).
std::string leading_rows(const std::filesystem::path& file, const std::string& header, std::size_t rows) {
  std::filesystem::path source = file;
  std::error_code ec;
  if (!std::filesystem::exists(source, ec)) source = partial_path(file);
  std::ifstream in(source, std::ios::binary);
  if (!in) throw CheckpointMismatch("cannot continue '" + file.string() + "': the file is missing");
  std::string text = header, line;
  if (!std::getline(in, line) || line + '\n' != header)
    throw CheckpointMismatch("cannot continue '" + source.string() + "': its columns differ from this run's");
  std::size_t kept = 0;
  for (; kept < rows && std::getline(in, line); ++kept) text += line + '\n';
  if (kept < rows)
    throw CheckpointMismatch("cannot continue '" + source.string() + "': it has " + std::to_string(kept) +
                             " rows, the checkpoint was written after " + std::to_string(rows));
  return text;
}

}  // namespace

std::string format_double_17(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::general, 17);
  return std::string(buffer, result.ptr);
}

ProbeWriter::ProbeWriter(const std::filesystem::path& file, const std::vector<std::string>& names)
    : ProbeWriter(file, names, header_line(names), 0) {}

ProbeWriter::ProbeWriter(const std::filesystem::path& file, const std::vector<std::string>& names,
                         const std::filesystem::path& previous, std::size_t rows)
    : ProbeWriter(file, names, leading_rows(previous, header_line(names), rows), rows) {}

ProbeWriter::ProbeWriter(const std::filesystem::path& file, const std::vector<std::string>& names,
                         const std::string& contents, std::size_t rows)
    : file_(file), columns_(names.size()), rows_(rows) {
  out_.open(file_.temp_path(), std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("ProbeWriter: cannot open '" + file_.temp_path().string() + "' for writing");
  out_ << contents;
  out_.flush();
  if (!out_) throw std::runtime_error("ProbeWriter: error writing '" + file_.temp_path().string() + "'");
}

ProbeWriter::~ProbeWriter() {
  if (!closed_) out_.close();  // file_ then removes the temporary
}

void ProbeWriter::write(double time, const std::vector<double>& values) {
  if (closed_) throw std::runtime_error("ProbeWriter::write: '" + file_.final_path().string() + "' is closed");
  if (values.size() != columns_) {
    throw std::runtime_error("ProbeWriter::write: " + std::to_string(values.size()) + " values for " +
                             std::to_string(columns_) + " probes in '" + file_.final_path().string() + "'");
  }
  std::string row = format_double_17(time);
  for (const double v : values) row += "," + format_double_17(v);
  row += '\n';
  out_ << row;
  out_.flush();
  if (!out_) throw std::runtime_error("ProbeWriter: error writing '" + file_.temp_path().string() + "'");
  ++rows_;
}

void ProbeWriter::close() {
  if (closed_) return;
  out_.close();
  if (!out_) throw std::runtime_error("ProbeWriter: error closing '" + file_.temp_path().string() + "'");
  file_.commit();
  closed_ = true;
}

}  // namespace spsph::io
