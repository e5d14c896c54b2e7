#pragma once
// `spsph compare A/output.h5 B/output.h5`: are two runs' outputs the same within a tolerance? For a
// port to another machine or backend (CUDA against OpenMP, ci/device-check.sh) and for a user's own
// regression checks. Every dataset of every frame is compared value by value, relative to the
// dataset's scale in that frame (its largest |value| in either file); the report gives, per dataset
// name (set/dataset, over all frames), the largest relative and absolute difference and the frame
// where the relative one is largest.

#include <ostream>
#include <string>

namespace spsph::app {

struct CompareCommandOptions {
  std::string a, b;     // two output.h5 files
  double rtol = 1e-10;  // values agree when |a - b| <= atol + rtol (largest |value| of the dataset)
  double atol = 0;
  bool quiet = false;  // only the verdict line
};

/// Exit codes: 0 the same within the tolerance, 1 they differ (values past it, or frames, sets or
/// datasets that only one file has, or other shapes), 2 bad input (a file missing, not HDF5, not
/// an spsph output; a negative tolerance).
int run_compare(const CompareCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace spsph::app
