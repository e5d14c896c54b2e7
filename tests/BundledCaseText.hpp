#pragma once
// The text of a bundled case file (cases/<name>.toml), for tests that edit or parse it.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace spsph::test {

inline std::string bundled_case_text(const std::string& name) {
  std::ifstream in(std::filesystem::path(SPSPH_SOURCE_DIR) / "cases" / (name + ".toml"));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace spsph::test
