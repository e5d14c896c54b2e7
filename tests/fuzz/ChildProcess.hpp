#pragma once
// Runs commands as child processes, a few at a time, each with a wall-clock limit and an address-space
// limit, capturing stdout and stderr to files (the fuzz driver's only contact with spsph).

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace spsph::fuzz {

struct Command {
  std::vector<std::string> argv;
  std::string stdout_path, stderr_path;
};

struct Outcome {
  int exit_code = -1;  // when exited normally
  int signal = 0;      // the signal that ended it (0: none)
  bool timed_out = false;
  std::string out, err;  // captured stdout and stderr
  double seconds = 0;
};

struct Limits {
  std::chrono::seconds wall{30};
  std::size_t address_space_bytes = 0;  // 0: unlimited
};

/// Runs every command, at most `jobs` at a time; `done(i, outcome)` is called in completion order.
/// A command past its wall-clock limit is killed (SIGKILL) and reported as timed out.
void run_all(const std::vector<Command>& commands, int jobs, const Limits& limits,
             const std::function<void(std::size_t, const Outcome&)>& done);

}  // namespace spsph::fuzz
