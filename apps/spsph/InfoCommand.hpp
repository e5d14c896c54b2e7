#pragma once
// `spsph info`: what this build is and where it runs.

#include <ostream>

namespace spsph::app {

struct InfoOptions {
  bool json = false;
};

int run_info(const InfoOptions& options, std::ostream& out);

}  // namespace spsph::app
