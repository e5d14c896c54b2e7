#pragma once
// Mutations of a case file's text, as a new user would make them by hand: lines deleted or
// duplicated, numbers changed to extremes (0, -1, +-1e308, nan, inf, huge integers), values of the
// wrong type, truncated files, keys nested absurdly deep, unknown or misspelled keys, misspelled
// choices, arrays of the wrong length. Deterministic for a given seed on every platform.

#include <cstdint>
#include <random>
#include <string>

namespace spsph::fuzz {

struct Mutant {
  std::string text;
  std::string description;  // what was done, e.g. "line 12: 0.08 -> 1e308"
};

class CaseMutator {
 public:
  explicit CaseMutator(std::uint64_t seed) : rng_(seed) {}

  /// One to three mutations of `text`.
  Mutant mutate(const std::string& text);

 private:
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng_() % n); }
  bool one_in(std::size_t n) { return below(n) == 0; }
  std::mt19937_64 rng_;
};

}  // namespace spsph::fuzz
