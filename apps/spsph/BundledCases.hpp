#pragma once
// The case files of cases/, compiled into the binary (cmake/EmbedCases.cmake), so that `spsph run`
// works from any directory and `spsph cases` can list them.

#include <string>
#include <vector>

namespace spsph::app {

struct BundledCase {
  const char* name;  // file stem, e.g. "bar1d_dyka1997_std_av"
  const char* text;  // the TOML
};

const std::vector<BundledCase>& bundled_cases();

/// The case `spsph run` runs when given none.
constexpr const char* default_case_name = "bar1d_dyka1997_std_av";

/// nullptr when there is no bundled case of that name.
const BundledCase* find_bundled_case(const std::string& name);

}  // namespace spsph::app
