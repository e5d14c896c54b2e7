#include "CompareCommand.hpp"

#include "Hdf5Reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <vector>

namespace spsph::app {

namespace {

namespace fs = std::filesystem;

constexpr int exit_same = 0, exit_differ = 1, exit_bad_input = 2;

/// The differences of one dataset name (e.g. "nodes/stress") over all frames.
struct DatasetDifference {
  std::size_t values = 0;  // compared
  std::size_t past = 0;    // past the tolerance
  double max_relative = 0, max_absolute = 0;
  std::string worst_frame;  // where max_relative is
};

/// The scale differences are measured against: the largest finite |value| of a dataset in one
/// frame, over both files (a max-norm: a value near zero is not held to a relative precision its
/// own size would demand, which roundoff alone would miss on another machine).
double dataset_scale(const std::vector<double>& a, const std::vector<double>& b) {
  double scale = 0;
  for (const auto* v : {&a, &b})
    for (double x : *v)
      if (std::isfinite(x)) scale = std::max(scale, std::abs(x));
  return scale;
}

/// One value pair: |a - b| <= atol + rtol scale passes; NaN passes only against NaN (the same
/// divergence), an infinity only against the same infinity.
void accumulate(DatasetDifference& d, double a, double b, double scale, const std::string& frame,
                const CompareCommandOptions& o) {
  ++d.values;
  double abs_diff = 0;
  if (std::isnan(a) || std::isnan(b))
    abs_diff = std::isnan(a) && std::isnan(b) ? 0.0 : INFINITY;
  else if (a != b)
    abs_diff = std::abs(a - b);  // inf against a finite value or the other infinity
  const bool ok = abs_diff <= o.atol + o.rtol * scale;
  if (!ok) ++d.past;
  const double rel = abs_diff == 0 ? 0.0 : (scale > 0 ? abs_diff / scale : INFINITY);
  if (rel > d.max_relative) {
    d.max_relative = rel;
    d.worst_frame = frame;
  }
  d.max_absolute = std::max(d.max_absolute, abs_diff);
}

void check_input(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Hdf5InputError("no such file '" + path + "'");
  if (fs::is_directory(path, ec)) throw Hdf5InputError("'" + path + "' is a directory; give its output.h5");
}

std::string name_in_frame(const std::string& dataset) {  // "/frames/000012/nodes/stress" -> "nodes/stress"
  const std::size_t start = std::string("/frames/").size();
  return dataset.substr(dataset.find('/', start) + 1);
}

std::string format(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

int compare(const CompareCommandOptions& o, std::ostream& out) {
  if (!(o.rtol >= 0) || !(o.atol >= 0))
    throw Hdf5InputError("--rtol and --atol must be >= 0 (got " + format(o.rtol) + ", " + format(o.atol) + ")");
  check_input(o.a);
  check_input(o.b);
  QuietHdf5Errors quiet;
  const H5Reader a(o.a), b(o.b);
  for (const H5Reader* f : {&a, &b})
    if (!f->is_group("/frames")) throw Hdf5InputError("'" + f->path() + "' has no /frames (not an spsph output file?)");

  std::vector<std::string> only;  // structural differences, reported as they are
  const auto frames_a = a.members("/frames"), frames_b = b.members("/frames");
  const std::set<std::string> in_b(frames_b.begin(), frames_b.end()), in_a(frames_a.begin(), frames_a.end());
  for (const auto& f : frames_a)
    if (!in_b.count(f)) only.push_back("frame " + f + " only in " + o.a);
  for (const auto& f : frames_b)
    if (!in_a.count(f)) only.push_back("frame " + f + " only in " + o.b);

  std::map<std::string, DatasetDifference> report;
  DatasetDifference& times = report["(frame_time)"];
  for (const auto& frame : frames_a) {
    if (!in_b.count(frame)) continue;
    const std::string group = "/frames/" + frame;
    const double ta = a.double_attribute(group, "time"), tb = b.double_attribute(group, "time");
    accumulate(times, ta, tb, std::max(std::abs(ta), std::abs(tb)), frame, o);
    const auto datasets_a = a.datasets(group), datasets_b = b.datasets(group);
    const std::set<std::string> has_b(datasets_b.begin(), datasets_b.end()),
        has_a(datasets_a.begin(), datasets_a.end());
    for (const auto& d : datasets_b)
      if (!has_a.count(d)) only.push_back(d + " only in " + o.b);
    for (const auto& d : datasets_a) {
      if (!has_b.count(d)) {
        only.push_back(d + " only in " + o.a);
        continue;
      }
      const auto va = a.read(d), vb = b.read(d);
      if (va.count != vb.count || va.components != vb.components) {
        only.push_back(d + ": " + std::to_string(va.count) + " x " + std::to_string(va.components) + " against " +
                       std::to_string(vb.count) + " x " + std::to_string(vb.components));
        continue;
      }
      DatasetDifference& diff = report[name_in_frame(d)];
      const double scale = dataset_scale(va.values, vb.values);
      for (std::size_t k = 0; k < va.values.size(); ++k) accumulate(diff, va.values[k], vb.values[k], scale, frame, o);
    }
  }

  std::size_t past = 0, values = 0;
  for (const auto& [name, d] : report) past += d.past, values += d.values;
  if (!o.quiet) {
    out << "comparing " << o.a << " with " << o.b << ": " << frames_a.size() << " and " << frames_b.size()
        << " frames; a value passes when |a - b| <= " << format(o.atol) << " + " << format(o.rtol)
        << " x (the largest |value| of its dataset in that frame)\n";
    out << "dataset                                   values  max rel diff  max abs diff  (frame)  past tolerance\n";
    for (const auto& [name, d] : report) {
      char line[256];
      std::snprintf(line, sizeof line, "%-40s %8zu  %12.3e  %12.3e  (%s)  %zu\n", name.c_str(), d.values,
                    d.max_relative, d.max_absolute, d.worst_frame.empty() ? "-" : d.worst_frame.c_str(), d.past);
      out << line;
    }
    for (const auto& s : only) out << "differs: " << s << "\n";
  }
  const bool same = past == 0 && only.empty();
  out << (same ? "same" : "DIFFERENT") << ": " << values << " values compared, " << past << " past the tolerance";
  if (!only.empty()) out << ", " << only.size() << " frames/datasets not in both or of other shapes";
  out << "\n";
  return same ? exit_same : exit_differ;
}

}  // namespace

int run_compare(const CompareCommandOptions& options, std::ostream& out, std::ostream& err) {
  try {
    return compare(options, out);
  } catch (const std::exception& e) {  // Hdf5InputError, and a file HDF5 cannot read
    err << "error: " << e.what() << "\n";
    return exit_bad_input;
  }
}

}  // namespace spsph::app
