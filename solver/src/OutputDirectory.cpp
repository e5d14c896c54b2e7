// The output directory of a run: created, locked against a second run, and started clean.

#include "RunOutput.hpp"

#include <spsph/io/AtomicFile.hpp>
#include <spsph/solver/RunCase.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace spsph::setup {

namespace fs = std::filesystem;

namespace {

/// Every file a run (and `spsph render` / tools/plot_run.py beside it) writes into its directory.
constexpr std::array<const char*, 8> run_files{
    "output.h5",        "output.xmf",   "probes.csv",    "flow.csv",
    "free_surface.csv", "summary.json", "checkpoint.h5", "checkpoint.previous.h5"};

std::string first_run_file(const fs::path& directory) {
  std::error_code ec;
  for (const char* name : run_files)
    for (const fs::path& file : {directory / name, io::partial_path(directory / name)})
      if (fs::exists(file, ec)) return file.filename().string();
  return {};
}

}  // namespace

OutputDirectory::OutputDirectory(const fs::path& directory, Start start) : directory_(directory) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec || !fs::is_directory(directory))
    throw OutputError("cannot create the output directory '" + directory.string() +
                      "': " + (ec ? ec.message() : std::string("a file of that name exists")));
  const fs::path lock = directory / ".spsph.lock";
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    throw OutputError("cannot write into the output directory '" + directory.string() + "': " + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    std::ifstream holder(lock);
    std::string pid;
    std::getline(holder, pid);
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw CaseSetupError("output directory '" + directory.string() + "' is in use by another spsph run" +
                         (pid.empty() ? std::string() : " (pid " + pid + ")") + "; choose another --out");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 || ::write(lock_fd_, pid.data(), pid.size()) < 0) {
    // The lock holds without the pid (it only helps the message above).
  }
  switch (start) {
    case Start::Fresh:
      if (const std::string found = first_run_file(directory); !found.empty()) {
        release();
        throw CaseSetupError("output directory '" + directory.string() + "' already holds a run's output (" + found +
                             "); pass --overwrite to replace it, or choose another --out");
      }
      break;
    case Start::Overwrite:
      remove_run_files();
      break;
    case Start::Continue:  // the files are continued; an old summary would describe the old run
      fs::remove(directory / "summary.json", ec);
      break;
  }
}

OutputDirectory::~OutputDirectory() { release(); }

void OutputDirectory::remove_run_files() {
  std::error_code ec;
  for (const char* name : run_files) {
    fs::remove(directory_ / name, ec);
    fs::remove(io::partial_path(directory_ / name), ec);
  }
  fs::remove_all(directory_ / "plots", ec);
}

// The lock file stays (removing it would let a run that opened it just before lock a file that
// no longer has a name while a third run locks a new one).
void OutputDirectory::release() {
  if (lock_fd_ < 0) return;
  ::close(lock_fd_);
  lock_fd_ = -1;
}

}  // namespace spsph::setup
