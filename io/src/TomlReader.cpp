// The generic case-file reader: keys, lines, suggestions, typed reads of a TOML table, value checks.

#include "TomlReader.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <sstream>

namespace spsph::io::detail {

namespace {

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string fmt(double v) {
  std::ostringstream s;
  s << std::setprecision(12) << v;
  return s.str();
}

std::string in_quotes(std::string_view s) { return "\"" + std::string(s) + "\""; }

std::string join(const std::vector<std::string_view>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + std::string(items[i]);
  return out;
}

std::string expected_one_of(const std::string& names, std::string_view got) {
  return "expected one of " + names + "; got " + in_quotes(got);
}

bool is_bare_key(std::string_view k) {
  if (k.empty()) return false;
  return std::all_of(k.begin(), k.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

std::string child_key(const std::string& prefix, std::string_view k) {
  const std::string part = is_bare_key(k) ? std::string(k) : in_quotes(k);
  return prefix.empty() ? part : prefix + "." + part;
}

std::string index_key(const std::string& prefix, std::size_t i) { return prefix + "[" + std::to_string(i) + "]"; }

std::string axis_key(const std::string& prefix, int axis) {
  return child_key(prefix, axis >= 0 && axis < 3 ? kAxisNames[axis] : std::to_string(axis));
}

int axis_index(std::string_view name) {
  for (int d = 0; d < 3; ++d)
    if (name == kAxisNames[d]) return d;
  return -1;
}

bool key_within(std::string_view key, std::string_view path) {
  if (!starts_with(key, path)) return false;
  return key.size() == path.size() || key[path.size()] == '.' || key[path.size()] == '[';
}

const char* type_name(toml::node_type t) {
  switch (t) {
    case toml::node_type::none:
      return "nothing";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
  }
  return "an unknown type";
}

int line_of(const toml::source_region& s) {
  return s.begin.line > static_cast<toml::source_index>(INT_MAX) ? 0 : static_cast<int>(s.begin.line);
}

std::string suggestion(std::string_view k, const std::vector<std::string_view>& allowed) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, k.size() / 3) + 1;
  for (const auto a : allowed) {
    const std::size_t d = edit_distance(k, a);
    if (d < best_distance) {
      best_distance = d;
      best = std::string(a);
    }
  }
  return best;
}

// ------------------------------------------------------------------------------------------------
// Checker

void Checker::fail(const std::string& key, const std::string& problem) const {
  const Where w = where_(key);
  throw CaseError(source_, key, w.line, problem + w.note);
}

void Checker::positive(const std::string& key, double v) const {
  if (!(v > 0) || !std::isfinite(v)) fail(key, "must be > 0, got " + fmt(v));
}

void Checker::non_negative(const std::string& key, double v) const {
  if (!(v >= 0) || !std::isfinite(v)) fail(key, "must be >= 0, got " + fmt(v));
}

void Checker::in_closed(const std::string& key, double v, double lo, double hi) const {
  if (!(v >= lo && v <= hi)) fail(key, "must be in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
}

void Checker::finite(const std::string& key, double v) const {
  if (!std::isfinite(v)) fail(key, "must be finite, got " + fmt(v));
}

void Checker::magnitude_at_most(const std::string& key, double v, double limit, const std::string& why) const {
  if (!(std::abs(v) <= limit)) fail(key, "magnitude " + fmt(std::abs(v)) + " is beyond " + fmt(limit) + why);
}

void Checker::unique_name(std::set<std::string>& seen, const std::string& key, const std::string& name,
                          const char* what) const {
  if (!seen.insert(name).second) fail(key, "duplicate " + std::string(what) + " name " + in_quotes(name));
}

// ------------------------------------------------------------------------------------------------
// Reader

Where Reader::where(const std::string& key, const toml::node* node, const toml::key* k) const {
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
    if (key_within(key, it->path)) return {0, " (set by --set " + it->text + ")"};
  }
  int line = node ? line_of(node->source()) : 0;
  if (line == 0 && k) line = line_of(k->source());
  return {line, ""};
}

void Reader::fail(const std::string& key, const toml::node* node, const std::string& problem) const {
  const Where w = where(key, node);
  throw CaseError(source_, key, w.line, problem + w.note);
}

Where Reader::lookup(const std::string& key) const {
  // A key the reader did not read itself, e.g. one point of `wall[0].points`, is on the line of the
  // nearest enclosing key it read.
  for (std::string k = key; !k.empty();) {
    const auto it = seen_.find(k);
    if (it != seen_.end()) return it->second;
    const auto cut = k.find_last_of(".[");
    if (cut == std::string::npos || cut == 0) break;
    k.erase(cut);
  }
  return where(key, nullptr);
}

// ------------------------------------------------------------------------------------------------
// Section

Section::Section(Reader& reader, const toml::table& table, std::string prefix, std::vector<std::string_view> allowed)
    : r_(reader), t_(table), prefix_(std::move(prefix)), allowed_(std::move(allowed)) {
  reject_unknown_keys();
}

const toml::node* Section::find(std::string_view k) {
  const toml::node* n = t_.get(k);
  if (n) r_.record(key(k), *n);
  return n;
}

void Section::missing(std::string_view k, const std::string& why) const {
  const std::string full = key(k);
  const Where w = r_.where(full, nullptr);
  throw CaseError(r_.source(), full, 0, "required key is missing" + why + w.note);
}

void Section::forbid(std::string_view k, const std::string& problem) {
  if (const toml::node* n = t_.get(k)) r_.fail(key(k), n, problem);
}

std::optional<double> Section::number(std::string_view k) {
  const toml::node* n = find(k);
  if (!n) return std::nullopt;
  return as_number(key(k), *n);
}

double Section::required_number(std::string_view k, const std::string& why) {
  const auto v = number(k);
  if (!v) missing(k, why);
  return *v;
}

std::optional<long> Section::integer(std::string_view k) {
  const toml::node* n = find(k);
  if (!n) return std::nullopt;
  return as_integer(key(k), *n);
}

long Section::required_integer(std::string_view k) {
  const auto v = integer(k);
  if (!v) missing(k);
  return *v;
}

bool Section::boolean(std::string_view k, bool fallback) {
  const toml::node* n = find(k);
  if (!n) return fallback;
  if (!n->is_boolean()) type_error(key(k), *n, "a boolean (true or false)");
  return n->as_boolean()->get();
}

std::optional<std::string> Section::string(std::string_view k) {
  const toml::node* n = find(k);
  if (!n) return std::nullopt;
  return as_string(key(k), *n);
}

std::optional<Vec3> Section::vector(std::string_view k, int dim) {
  const toml::node* n = find(k);
  if (!n) return std::nullopt;
  const toml::array& a = sized_array(key(k), *n, dim, "numbers");
  Vec3 v{};
  for (int d = 0; d < dim; ++d) v[d] = as_number(index_key(key(k), d), a[d]);
  return v;
}

Vec3 Section::required_vector(std::string_view k, int dim) {
  const auto v = vector(k, dim);
  if (!v) missing(k);
  return *v;
}

std::optional<std::array<int, 3>> Section::int_vector(std::string_view k, int dim) {
  const toml::node* n = find(k);
  if (!n) return std::nullopt;
  const toml::array& a = sized_array(key(k), *n, dim, "integers");
  std::array<int, 3> v{1, 1, 1};
  for (int d = 0; d < dim; ++d) {
    const long x = as_integer(index_key(key(k), d), a[d]);
    if (x < INT_MIN || x > INT_MAX)
      r_.fail(index_key(key(k), d), &a[d], "value " + std::to_string(x) + " is too large");
    v[d] = static_cast<int>(x);
  }
  return v;
}

std::optional<std::vector<Vec3>> Section::points(std::string_view k, int dim, std::size_t min_count) {
  const toml::node* n = find(k);
  if (!n) return std::nullopt;
  if (!n->is_array()) type_error(key(k), *n, "an array of points");
  const toml::array& a = *n->as_array();
  if (a.size() < min_count)
    r_.fail(key(k), n, "needs at least " + std::to_string(min_count) + " points, got " + std::to_string(a.size()));
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string item = index_key(key(k), i);
    const toml::array& p = sized_array(item, a[i], dim, "numbers");
    Vec3 v{};
    for (int d = 0; d < dim; ++d) v[d] = as_number(index_key(item, d), p[d]);
    out.push_back(v);
  }
  return out;
}

std::optional<std::vector<std::string>> Section::strings(std::string_view k) {
  const toml::node* n = find(k);
  if (!n) return std::nullopt;
  if (!n->is_array()) type_error(key(k), *n, "an array of strings");
  std::vector<std::string> out;
  const toml::array& a = *n->as_array();
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(as_string(index_key(key(k), i), a[i]));
  return out;
}

const toml::table* Section::table(std::string_view k) {
  const toml::node* n = find(k);
  if (!n) return nullptr;
  if (!n->is_table()) type_error(key(k), *n, "a table");
  return n->as_table();
}

std::vector<const toml::table*> Section::tables(std::string_view k) {
  std::vector<const toml::table*> out;
  const toml::node* n = find(k);
  if (!n) return out;
  if (!n->is_array()) type_error(key(k), *n, "an array of tables ([[" + std::string(k) + "]])");
  const toml::array& a = *n->as_array();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_table()) type_error(index_key(key(k), i), a[i], "a table");
    r_.record(index_key(key(k), i), a[i]);
    out.push_back(a[i].as_table());
  }
  return out;
}

void Section::type_error(const std::string& full, const toml::node& n, const std::string& expected) const {
  r_.fail(full, &n, "expected " + expected + ", got " + type_name(n.type()));
}

double Section::as_number(const std::string& full, const toml::node& n) const {
  double v = 0;
  if (n.is_integer())
    v = static_cast<double>(n.as_integer()->get());
  else if (n.is_floating_point())
    v = n.as_floating_point()->get();
  else
    type_error(full, n, "a number");
  if (!std::isfinite(v)) r_.fail(full, &n, "must be finite, got " + fmt(v));
  return v;
}

long Section::as_integer(const std::string& full, const toml::node& n) const {
  if (!n.is_integer()) type_error(full, n, "an integer");
  const std::int64_t v = n.as_integer()->get();
  if (v < LONG_MIN || v > LONG_MAX) r_.fail(full, &n, "value is too large");
  return static_cast<long>(v);
}

std::string Section::as_string(const std::string& full, const toml::node& n) const {
  if (!n.is_string()) type_error(full, n, "a string");
  return n.as_string()->get();
}

const toml::array& Section::sized_array(const std::string& full, const toml::node& n, int dim, const char* what) const {
  const std::string expected = std::to_string(dim) + (dim == 1 ? " value" : " values");
  if (!n.is_array()) type_error(full, n, "an array of " + expected.substr(0, expected.find(' ')) + " " + what);
  const toml::array& a = *n.as_array();
  if (a.size() != static_cast<std::size_t>(dim)) {
    r_.fail(full, &n, "expected " + expected + " (dim = " + std::to_string(dim) + "), got " + std::to_string(a.size()));
  }
  return a;
}

void Section::reject_unknown_keys() const {
  const toml::key* first = nullptr;
  const toml::node* first_node = nullptr;
  long first_line = LONG_MAX;
  for (auto&& [k, v] : t_) {
    if (std::find(allowed_.begin(), allowed_.end(), k.str()) != allowed_.end()) continue;
    int line = line_of(k.source());
    if (line == 0) line = line_of(v.source());
    const long order = line == 0 ? LONG_MAX - 1 : line;  // keys from --set after those in the file
    if (!first || order < first_line) {
      first = &k;
      first_node = &v;
      first_line = order;
    }
  }
  if (!first) return;
  std::string full = key(first->str());
  // An override that created a sub-table under an unknown key is reported by its full path.
  for (const auto& o : r_.overrides())
    if (key_within(o.path, full)) full = o.path;
  std::string problem = "unknown key";
  const std::string guess = suggestion(first->str(), allowed_);
  if (!guess.empty()) problem += " (did you mean '" + guess + "'?)";
  const Where w = r_.where(full, first_node, first);
  throw CaseError(r_.source(), full, w.line, problem + w.note);
}

}  // namespace spsph::io::detail
