#pragma once
// `spsph run`, `spsph validate` and `spsph cases`.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace spsph::app {

struct RunCommandOptions {
  std::string case_path;         // a file, a bundled case name, or empty for the default case
  std::string output_directory;  // default: out/<case name>
  std::optional<double> end_time;
  std::optional<long> max_steps;
  std::vector<std::string> overrides;  // --set key=value
  bool quiet = false;
  std::optional<double> checkpoint_every;  // --checkpoint-every T [s]
  std::string restart;                     // --restart OUT/checkpoint.h5
  bool overwrite = false;                  // --overwrite
  bool timers = false;                     // --timers: per-kernel wall time of the stepping loop
};

int run_run(const RunCommandOptions& options, std::ostream& out, std::ostream& err);
int run_validate(const RunCommandOptions& options, std::ostream& out, std::ostream& err);
int run_cases(std::ostream& out);

}  // namespace spsph::app
