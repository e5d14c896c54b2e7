// Case-file section [output]: what a run writes besides its frames (the frame interval is
// time.output_interval).

#include "CaseSections.hpp"

#include <cmath>

namespace spsph::io::detail {

OutputConfig read_output(Section& top) {
  OutputConfig c;
  if (const toml::table* t = top.table("output")) {
    Section s(top.reader(), *t, "output", {"checkpoint_interval", "flow_window"});
    c.checkpoint_interval = s.number("checkpoint_interval", c.checkpoint_interval);
    if (s.has("flow_window")) {
      const Vec3 w = s.required_vector("flow_window", 2);
      if (!(std::isfinite(w[0]) && std::isfinite(w[1]) && w[1] > w[0]))
        s.fail("flow_window", "expected [x_min, x_max] with x_max > x_min, in m");
      c.has_flow_window = true;
      c.flow_window = {w[0], w[1]};
    }
  }
  return c;
}

void check_output(const OutputConfig& o, const Checker& check) {
  check.non_negative("output.checkpoint_interval", o.checkpoint_interval);
  check.finite("output.checkpoint_interval", o.checkpoint_interval);
}

}  // namespace spsph::io::detail
