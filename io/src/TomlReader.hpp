#pragma once
// The generic part of the case-file reader (private to spsph::io): dotted keys, where a key's value
// came from (its line, or the --set that gave it), typo suggestions, typed reads of one TOML table
// (Section), and the value checks of validation (Checker). Nothing here knows the case schema.

#include <spsph/io/CaseConfig.hpp>
#include <spsph/io/CaseFile.hpp>
#include <spsph/io/NameTable.hpp>

#include <toml++/toml.h>

#include <array>
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace spsph::io::detail {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegree = kPi / 180.0;
inline constexpr std::array<const char*, 3> kAxisNames = {"x", "y", "z"};

/// A number as messages print it (12 significant digits).
std::string fmt(double v);

/// "[a, b]": the first n components of v.
template <class T>
std::string fmt_vec(const T& v, int n) {
  std::string out = "[";
  for (int d = 0; d < n; ++d) out += (d ? ", " : "") + fmt(static_cast<double>(v[d]));
  return out + "]";
}

std::string in_quotes(std::string_view s);
std::string join(const std::vector<std::string_view>& items);

/// "expected one of <names>; got "<s>"": the message for a string outside a closed choice.
std::string expected_one_of(const std::string& names, std::string_view got);

/// A TOML bare key: letters, digits, '_' and '-'.
bool is_bare_key(std::string_view k);

/// Dotted key of child `k` of the table at `prefix` ("" for the root).
std::string child_key(const std::string& prefix, std::string_view k);
std::string index_key(const std::string& prefix, std::size_t i);
/// `prefix.x` for axis 0, and so on.
std::string axis_key(const std::string& prefix, int axis);
/// 0, 1, 2 for "x", "y", "z"; -1 otherwise.
int axis_index(std::string_view name);

/// `key` is `path` or inside it.
bool key_within(std::string_view key, std::string_view path);

/// "a string", "an integer", ...: a TOML type as messages name it.
const char* type_name(toml::node_type t);

/// 1-based line of a source region; 0 when unknown (a node made by --set).
int line_of(const toml::source_region& s);

/// The allowed key closest to `k`, if it is close enough to be a likely typo; "" otherwise.
std::string suggestion(std::string_view k, const std::vector<std::string_view>& allowed);

/// Where a key's value came from: its line in the case file, or the --set that gave it.
struct Where {
  int line = 0;
  std::string note;  // appended to the problem, e.g. " (set by --set time.dt=0)"
};

struct Override {
  std::string path;  // canonical dotted key, e.g. "boundary[0].fixed_velocity.x"
  std::string text;  // as given, "key=value"
};

using Locator = std::function<Where(const std::string& key)>;

/// Range and cross-field checks of converted values. A failure names the case-file key, located by
/// the Locator (no line for validate_case on a hand-made CaseConfig).
class Checker {
 public:
  Checker(std::string source, Locator where) : source_(std::move(source)), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  void positive(const std::string& key, double v) const;
  void non_negative(const std::string& key, double v) const;
  void in_closed(const std::string& key, double v, double lo, double hi) const;
  void finite(const std::string& key, double v) const;
  /// |v| <= limit; `why` says where the limit comes from, e.g. " m/s^2 (about 1000 g)".
  void magnitude_at_most(const std::string& key, double v, double limit, const std::string& why) const;
  /// `name` is not in `seen` (then adds it): the names of [[block]], [[boundary]] and [[probe]]
  /// entries are unique; `what` names the entry kind in the message.
  void unique_name(std::set<std::string>& seen, const std::string& key, const std::string& name,
                   const char* what) const;

 private:
  std::string source_;
  Locator where_;
};

/// The state of one conversion: the source name, the overrides applied, and where each key read
/// so far came from (for the line numbers of validation messages).
class Reader {
 public:
  Reader(std::string source, std::vector<Override> overrides)
      : source_(std::move(source)), overrides_(std::move(overrides)) {}

  const std::string& source() const { return source_; }
  const std::vector<Override>& overrides() const { return overrides_; }

  Where where(const std::string& key, const toml::node* node, const toml::key* k = nullptr) const;
  [[noreturn]] void fail(const std::string& key, const toml::node* node, const std::string& problem) const;
  void record(const std::string& key, const toml::node& node) { seen_[key] = where(key, &node); }
  Where lookup(const std::string& key) const;

  /// Checks located by what this reader has read: a rule checked while reading reports the same
  /// line as validation would.
  Checker checker() const {
    return Checker(source_, [this](const std::string& key) { return lookup(key); });
  }

 private:
  std::string source_;
  std::vector<Override> overrides_;
  std::map<std::string, Where> seen_;
};

/// One TOML table of the schema: rejects unknown keys on construction, then reads typed values.
class Section {
 public:
  Section(Reader& reader, const toml::table& table, std::string prefix, std::vector<std::string_view> allowed);

  Reader& reader() const { return r_; }
  std::string key(std::string_view k) const { return child_key(prefix_, k); }
  const std::string& prefix() const { return prefix_; }
  bool has(std::string_view k) const { return t_.get(k) != nullptr; }

  const toml::node* find(std::string_view k);

  [[noreturn]] void missing(std::string_view k, const std::string& why = "") const;

  /// Fails if `k` is present (a key that does not apply, e.g. another material model's).
  void forbid(std::string_view k, const std::string& problem);

  std::optional<double> number(std::string_view k);
  double number(std::string_view k, double fallback) { return number(k).value_or(fallback); }
  double required_number(std::string_view k, const std::string& why = "");

  std::optional<long> integer(std::string_view k);
  long required_integer(std::string_view k);

  bool boolean(std::string_view k, bool fallback);

  std::optional<std::string> string(std::string_view k);

  /// A string that must be one of the names of `table`; returns its value.
  template <class T, std::size_t N>
  std::optional<T> choice(std::string_view k, const std::array<Named<T>, N>& table) {
    const auto s = string(k);
    if (!s) return std::nullopt;
    if (const auto v = parse_name(table, *s)) return v;
    fail(k, expected_one_of(name_list(table), *s));
  }

  /// An array of exactly `dim` numbers.
  std::optional<Vec3> vector(std::string_view k, int dim);
  Vec3 required_vector(std::string_view k, int dim);

  /// An array of exactly `dim` integers in [INT_MIN, INT_MAX].
  std::optional<std::array<int, 3>> int_vector(std::string_view k, int dim);

  /// An array of at least `min_count` points of `dim` numbers each, e.g. [[0, 0], [4, 0]].
  std::optional<std::vector<Vec3>> points(std::string_view k, int dim, std::size_t min_count);

  /// An array of strings (any length).
  std::optional<std::vector<std::string>> strings(std::string_view k);

  /// A sub-table.
  const toml::table* table(std::string_view k);

  /// An array of tables ([[k]] entries).
  std::vector<const toml::table*> tables(std::string_view k);

  [[noreturn]] void fail(std::string_view k, const std::string& problem) const { r_.fail(key(k), t_.get(k), problem); }

 private:
  [[noreturn]] void type_error(const std::string& full, const toml::node& n, const std::string& expected) const;
  double as_number(const std::string& full, const toml::node& n) const;
  long as_integer(const std::string& full, const toml::node& n) const;
  std::string as_string(const std::string& full, const toml::node& n) const;
  const toml::array& sized_array(const std::string& full, const toml::node& n, int dim, const char* what) const;
  void reject_unknown_keys() const;

  Reader& r_;
  const toml::table& t_;
  std::string prefix_;
  std::vector<std::string_view> allowed_;
};

}  // namespace spsph::io::detail
