#include "CaseCommands.hpp"

#include "BundledCases.hpp"

#include <spsph/io/CaseFile.hpp>
#include <spsph/io/Names.hpp>
#include <spsph/solver/RunCase.hpp>

#include <Kokkos_Core.hpp>

#include <unistd.h>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace spsph::app {

const BundledCase* find_bundled_case(const std::string& name) {
  for (const auto& c : bundled_cases())
    if (name == c.name) return &c;
  return nullptr;
}

namespace {

/// Exit codes: 0 success, 1 run-time failure, 2 bad input (case file, options).
constexpr int exit_bad_input = 2;
constexpr int exit_failure = 1;

io::CaseConfig load_case(const RunCommandOptions& options) {
  const std::string name = options.case_path.empty() ? default_case_name : options.case_path;
  if (std::filesystem::exists(name)) return io::parse_case_file(name, options.overrides);
  if (const BundledCase* bundled = find_bundled_case(name)) {
    auto config =
        io::parse_case_string(bundled->text, std::string("<bundled>/") + bundled->name + ".toml", options.overrides);
    if (config.name.empty()) config.name = bundled->name;
    return config;
  }
  throw io::CaseError(name, "", 0, "no such case file, and no bundled case of that name (see `spsph cases`)");
}

std::string describe(const io::CaseConfig& c) {
  std::size_t nodes = 0;
  for (const auto& b : c.blocks) {
    std::size_t n = 1;
    for (int d = 0; d < c.dim; ++d) n *= static_cast<std::size_t>(b.count[d]);
    nodes += n;
  }
  std::ostringstream s;
  s << c.dim << "D, " << nodes << " nodes, dx = " << c.dx << " m, " << io::to_string(c.material.model) << ", "
    << io::to_string(c.method.method) << ", end time " << c.time.end_time << " s";
  return s.str();
}

}  // namespace

int run_validate(const RunCommandOptions& options, std::ostream& out, std::ostream& err) {
  try {
    const auto config = load_case(options);
    check_case_set_up(config);  // everything run checks before it writes, nothing written
    const double dt = case_time_step(config);
    out << config.source << ": ok (" << describe(config) << ", dt = " << dt << " s)\n";
    return 0;
  } catch (const io::CaseError& e) {
    err << "error: " << e.what() << "\n";
  } catch (const CaseSetupError& e) {
    err << "error: " << e.what() << "\n";
  } catch (const std::exception& e) {
    // A set-up failure no case check foresaw: a missing check, reported as a failure, not bad input.
    err << "error: the set-up failed: " << e.what() << "\n";
    return exit_failure;
  }
  return exit_bad_input;
}

int run_run(const RunCommandOptions& options, std::ostream& out, std::ostream& err) {
  io::CaseConfig config;
  RunOptions run;
  run.end_time = options.end_time;
  run.max_steps = options.max_steps;
  try {
    config = load_case(options);
    check_case_supported(config);
    case_time_step(config);
    check_run_length(config, run);
  } catch (const io::CaseError& e) {
    err << "error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const CaseSetupError& e) {
    err << "error: " << e.what() << "\n";
    return exit_bad_input;
  }
  run.output_directory = options.output_directory.empty() ? std::filesystem::path("out") / config.name
                                                          : std::filesystem::path(options.output_directory);
  run.log = options.quiet ? nullptr : &out;
  run.live_progress = !options.quiet && isatty(STDOUT_FILENO);
  try {
    run_case(config, run);
    return 0;
  } catch (const CaseSetupError& e) {
    err << "error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::exception& e) {
    err << "error: run failed: " << e.what() << " (no complete output was left in " << run.output_directory.string()
        << ")\n";
    return exit_failure;
  }
}

int run_cases(std::ostream& out) {
  out << "bundled cases (run one with `spsph run NAME`; the default is " << default_case_name << "):\n";
  for (const auto& c : bundled_cases()) {
    std::string summary;
    try {
      const auto config = io::parse_case_string(c.text, c.name);
      summary = describe(config);
    } catch (const std::exception& e) {
      summary = std::string("invalid: ") + e.what();
    }
    // First comment line of the file, as a title.
    std::string title;
    std::istringstream lines(c.text);
    std::string line;
    while (std::getline(lines, line))
      if (line.rfind("# ", 0) == 0) {
        title = line.substr(2);
        break;
      }
    out << "  " << c.name << "\n      " << title << "\n      " << summary << "\n";
  }
  return 0;
}

}  // namespace spsph::app
