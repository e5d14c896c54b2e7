// Case-file section [output]: what a run writes besides its frames (the frame interval is
// time.output_interval).

#include "CaseSections.hpp"

namespace spsph::io::detail {

OutputConfig read_output(Section& top) {
  OutputConfig c;
  if (const toml::table* t = top.table("output")) {
    Section s(top.reader(), *t, "output", {"checkpoint_interval"});
    c.checkpoint_interval = s.number("checkpoint_interval", c.checkpoint_interval);
  }
  return c;
}

void check_output(const OutputConfig& o, const Checker& check) {
  check.non_negative("output.checkpoint_interval", o.checkpoint_interval);
  check.finite("output.checkpoint_interval", o.checkpoint_interval);
}

}  // namespace spsph::io::detail
