#pragma once
// summary.json: one object describing a run, written atomically (it appears complete or not at
// all) and read back (restart, tests). Key order: "case", "backend", "threads", "n_nodes",
// "n_stress_points", "steps", "final_time", "wall_seconds", "node_steps_per_s", then
// `extra_strings` in order, then "metrics", then "series" (arrays of numbers) when there are any.
// nlohmann-json writes and reads it: doubles in their shortest round-trip form (a written double
// reads back bit for bit), non-finite doubles as null (read back as NaN). The layout: one member
// per line, two-space indents, each array on one line.

#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace spsph::io {

struct RunSummary {
  std::string case_name, backend;
  int threads = 1;
  std::size_t n_nodes = 0, n_stress_points = 0;
  long steps = 0;
  double final_time = 0, wall_seconds = 0, node_steps_per_s = 0;
  std::vector<std::pair<std::string, std::string>> extra_strings;  // e.g. {"method", "standard_sph"}
  std::vector<std::pair<std::string, double>> metrics;             // case-specific results
  /// Arrays written after "metrics" under "series" (omitted when empty), e.g. the final
  /// free-surface profile of a flow.
  std::vector<std::pair<std::string, std::vector<double>>> series;
};

/// The JSON text (trailing newline). Throws std::runtime_error if an extra key repeats a fixed key
/// or another extra key, or a metric or series name repeats (JSON objects need unique keys).
std::string summary_json(const RunSummary& summary);

/// Writes summary_json(summary) to `file` via `<file>.partial` + rename.
void write_summary_json(const std::filesystem::path& file, const RunSummary& summary);

/// The summary in `text` (as summary_json writes it). Throws std::runtime_error naming the problem
/// (not JSON, a fixed key missing or of the wrong type, a member that is neither).
RunSummary parse_summary_json(const std::string& text);

/// parse_summary_json of the file's contents; errors name the file.
RunSummary read_summary_json(const std::filesystem::path& file);

}  // namespace spsph::io
