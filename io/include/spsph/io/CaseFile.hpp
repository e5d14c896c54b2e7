#pragma once
// Case files (TOML, docs/case-format.md) -> validated CaseConfig.
//
// Every problem is reported as a CaseError naming the dotted key (e.g. `block[0].origin`) and, when
// known, the line of the case file it is on.

#include <spsph/io/CaseConfig.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace spsph::io {

/// A problem with a case file. what() is "<source>:<line>: <key>: <problem>"; the line is left out
/// when unknown (line() == 0, e.g. a missing key or a value given by --set) and the key when empty
/// (a TOML syntax error, an unreadable file).
class CaseError : public std::runtime_error {
 public:
  CaseError(std::string source, std::string key, int line, std::string problem);

  const std::string& source() const { return source_; }
  const std::string& key() const { return key_; }
  int line() const { return line_; }  // 1-based; 0: unknown
  const std::string& problem() const { return problem_; }

 private:
  std::string source_;
  std::string key_;
  int line_;
  std::string problem_;
};

/// Reads, converts and validates a case file. `overrides` are `key=value` strings (the CLI's
/// `--set`): a dotted key path (array entries as `boundary[0].name`) and a value in TOML syntax
/// (a bare word such as `drucker_prager` is taken as a string). They are applied in order to the
/// parsed TOML before conversion. The case name defaults to the file stem.
CaseConfig parse_case_file(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});

/// As parse_case_file, for TOML text; `source_name` is used in messages, as CaseConfig::source and
/// (its stem) as the default case name.
CaseConfig parse_case_string(const std::string& toml_text, const std::string& source_name,
                             const std::vector<std::string>& overrides = {});

/// Checks the values of a CaseConfig (ranges, cross-field rules); throws CaseError (without line
/// numbers) naming the case-file key. parse_case_file/parse_case_string call it.
void validate_case(const CaseConfig& config);

}  // namespace spsph::io
