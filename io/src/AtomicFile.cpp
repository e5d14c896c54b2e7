#include <spsph/io/AtomicFile.hpp>

#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

namespace spsph::io {

namespace fs = std::filesystem;

fs::path partial_path(const fs::path& final_path) {
  fs::path p = final_path;
  p += ".partial";
  return p;
}

AtomicFile::AtomicFile(fs::path final_path) : final_(std::move(final_path)), temp_(partial_path(final_)) {
  if (final_.empty()) throw std::runtime_error("AtomicFile: empty file name");
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : final_(std::move(other.final_)), temp_(std::move(other.temp_)), committed_(other.committed_) {
  other.final_.clear();
  other.temp_.clear();
  other.committed_ = false;
}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
  if (this != &other) {
    discard();
    final_ = std::move(other.final_);
    temp_ = std::move(other.temp_);
    committed_ = other.committed_;
    other.final_.clear();
    other.temp_.clear();
    other.committed_ = false;
  }
  return *this;
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::commit() {
  if (committed_) return;
  if (temp_.empty()) throw std::runtime_error("AtomicFile::commit: no file");
  std::error_code ec;
  if (!fs::exists(temp_, ec)) {
    throw std::runtime_error("cannot finish '" + final_.string() + "': temporary '" + temp_.string() +
                             "' does not exist");
  }
  fs::rename(temp_, final_, ec);  // POSIX rename: replaces an existing final file atomically
  if (ec) {
    throw std::runtime_error("cannot rename '" + temp_.string() + "' to '" + final_.string() + "': " + ec.message());
  }
  committed_ = true;
}

void AtomicFile::discard() noexcept {
  if (committed_ || temp_.empty()) return;
  std::error_code ec;
  if (fs::is_directory(temp_, ec)) return;  // not ours: never remove a directory in its place
  fs::remove(temp_, ec);                    // best effort: runs from destructors, possibly during unwinding
}

void write_file_atomically(const fs::path& path, std::string_view contents) {
  AtomicFile file(path);
  {
    std::ofstream out(file.temp_path(), std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open '" + file.temp_path().string() + "' for writing");
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) throw std::runtime_error("error writing '" + file.temp_path().string() + "'");
  }
  file.commit();
}

}  // namespace spsph::io
