#pragma once
// A pre-scan of TOML text for absurd nesting (private to spsph::io). toml++ builds and destroys its
// tree recursively: a key or table header nested ~50,000 levels deep (`a.a.a...a = 1`) exhausts the
// stack and kills the process, where a bad case file must be refused with a message. The scan
// itself is iterative.

#include <cstddef>
#include <string_view>

namespace spsph::io::detail {

/// Deepest nesting a case file may use: dotted keys, table headers, inline tables and arrays
/// together. The case format itself needs at most 4 (`boundary[0].fixed_velocity.x`).
inline constexpr std::size_t kMaxTomlNesting = 64;

/// The first line (1-based) of `text` whose key, header, inline table or array sits more than
/// `max_depth` levels deep; 0 when none does. Tolerates malformed TOML (the parser reports that).
int line_nested_deeper_than(std::string_view text, std::size_t max_depth);

}  // namespace spsph::io::detail
