// Case-file reader: TOML (toml++) -> CaseConfig, then validate_case. The schema is
// docs/case-format.md; keep the two in step.
//
// Structure: parse the text, apply the --set overrides to the TOML tree, convert section by section
// (each Section rejects unknown keys and type errors, and records where every key it read came
// from), then run the range/cross-field checks of validate_case with those locations.

#include <spsph/io/CaseFile.hpp>
#include <spsph/io/Names.hpp>

#include <toml++/toml.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

namespace spsph::io {

namespace {

std::string compose_message(const std::string& source, const std::string& key, int line, const std::string& problem) {
  std::string out = source;
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  if (!key.empty()) out += key + ": ";
  return out + problem;
}

}  // namespace

CaseError::CaseError(std::string source, std::string key, int line, std::string problem)
    : std::runtime_error(compose_message(source, key, line, problem)),
      source_(std::move(source)),
      key_(std::move(key)),
      line_(line),
      problem_(std::move(problem)) {}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;
constexpr const char* kAxisNames[3] = {"x", "y", "z"};

std::string fmt(double v) {
  std::ostringstream s;
  s << std::setprecision(12) << v;
  return s.str();
}

template <class T>
std::string fmt_vec(const T& v, int n) {
  std::string out = "[";
  for (int d = 0; d < n; ++d) out += (d ? ", " : "") + fmt(static_cast<double>(v[d]));
  return out + "]";
}

std::string in_quotes(std::string_view s) { return "\"" + std::string(s) + "\""; }

std::string join(const std::vector<std::string_view>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + std::string(items[i]);
  return out;
}

bool is_bare_key(std::string_view k) {
  if (k.empty()) return false;
  return std::all_of(k.begin(), k.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

/// Dotted key of child `k` of the table at `prefix` ("" for the root).
std::string child_key(const std::string& prefix, std::string_view k) {
  const std::string part = is_bare_key(k) ? std::string(k) : in_quotes(k);
  return prefix.empty() ? part : prefix + "." + part;
}

std::string index_key(const std::string& prefix, std::size_t i) { return prefix + "[" + std::to_string(i) + "]"; }

std::string axis_key(const std::string& prefix, int axis) {
  return child_key(prefix, axis >= 0 && axis < 3 ? kAxisNames[axis] : std::to_string(axis));
}

/// `key` is `path` or inside it.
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

/// The allowed key closest to `k`, if it is close enough to be a likely typo.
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

class Reader {
 public:
  Reader(std::string source, std::vector<Override> overrides)
      : source_(std::move(source)), overrides_(std::move(overrides)) {}

  const std::string& source() const { return source_; }
  const std::vector<Override>& overrides() const { return overrides_; }

  Where where(const std::string& key, const toml::node* node, const toml::key* k = nullptr) const {
    for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
      if (key_within(key, it->path)) return {0, " (set by --set " + it->text + ")"};
    }
    int line = node ? line_of(node->source()) : 0;
    if (line == 0 && k) line = line_of(k->source());
    return {line, ""};
  }

  [[noreturn]] void fail(const std::string& key, const toml::node* node, const std::string& problem) const {
    const Where w = where(key, node);
    throw CaseError(source_, key, w.line, problem + w.note);
  }

  void record(const std::string& key, const toml::node& node) { seen_[key] = where(key, &node); }

  Where lookup(const std::string& key) const {
    const auto it = seen_.find(key);
    if (it != seen_.end()) return it->second;
    return where(key, nullptr);
  }

 private:
  std::string source_;
  std::vector<Override> overrides_;
  std::map<std::string, Where> seen_;
};

/// One TOML table of the schema: rejects unknown keys on construction, then reads typed values.
class Section {
 public:
  Section(Reader& reader, const toml::table& table, std::string prefix, std::vector<std::string_view> allowed)
      : r_(reader), t_(table), prefix_(std::move(prefix)), allowed_(std::move(allowed)) {
    reject_unknown_keys();
  }

  std::string key(std::string_view k) const { return child_key(prefix_, k); }
  const std::string& prefix() const { return prefix_; }
  bool has(std::string_view k) const { return t_.get(k) != nullptr; }

  const toml::node* find(std::string_view k) {
    const toml::node* n = t_.get(k);
    if (n) r_.record(key(k), *n);
    return n;
  }

  [[noreturn]] void missing(std::string_view k, const std::string& why = "") const {
    const std::string full = key(k);
    const Where w = r_.where(full, nullptr);
    throw CaseError(r_.source(), full, 0, "required key is missing" + why + w.note);
  }

  /// Fails if `k` is present (a key that does not apply, e.g. another material model's).
  void forbid(std::string_view k, const std::string& problem) {
    if (const toml::node* n = t_.get(k)) r_.fail(key(k), n, problem);
  }

  std::optional<double> number(std::string_view k) {
    const toml::node* n = find(k);
    if (!n) return std::nullopt;
    return as_number(key(k), *n);
  }
  double number(std::string_view k, double fallback) { return number(k).value_or(fallback); }
  double required_number(std::string_view k, const std::string& why = "") {
    const auto v = number(k);
    if (!v) missing(k, why);
    return *v;
  }

  std::optional<long> integer(std::string_view k) {
    const toml::node* n = find(k);
    if (!n) return std::nullopt;
    return as_integer(key(k), *n);
  }
  long required_integer(std::string_view k) {
    const auto v = integer(k);
    if (!v) missing(k);
    return *v;
  }

  bool boolean(std::string_view k, bool fallback) {
    const toml::node* n = find(k);
    if (!n) return fallback;
    if (!n->is_boolean()) type_error(key(k), *n, "a boolean (true or false)");
    return n->as_boolean()->get();
  }

  std::optional<std::string> string(std::string_view k) {
    const toml::node* n = find(k);
    if (!n) return std::nullopt;
    return as_string(key(k), *n);
  }

  /// A string that must be one of `choices`; returns its index.
  std::optional<std::size_t> choice(std::string_view k, const std::vector<std::string_view>& choices) {
    const toml::node* n = find(k);
    if (!n) return std::nullopt;
    const std::string s = as_string(key(k), *n);
    for (std::size_t i = 0; i < choices.size(); ++i)
      if (s == choices[i]) return i;
    r_.fail(key(k), n, "expected one of " + join(choices) + "; got " + in_quotes(s));
  }

  /// An array of exactly `dim` numbers.
  std::optional<Vec3> vector(std::string_view k, int dim) {
    const toml::node* n = find(k);
    if (!n) return std::nullopt;
    const toml::array& a = sized_array(key(k), *n, dim, "numbers");
    Vec3 v{};
    for (int d = 0; d < dim; ++d) v[d] = as_number(index_key(key(k), d), a[d]);
    return v;
  }
  Vec3 required_vector(std::string_view k, int dim) {
    const auto v = vector(k, dim);
    if (!v) missing(k);
    return *v;
  }

  /// An array of exactly `dim` integers in [lo, INT_MAX].
  std::optional<std::array<int, 3>> int_vector(std::string_view k, int dim) {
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

  /// An array of at least `min_count` points of `dim` numbers each, e.g. [[0, 0], [4, 0]].
  std::optional<std::vector<Vec3>> points(std::string_view k, int dim, std::size_t min_count) {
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

  /// An array of strings (any length).
  std::optional<std::vector<std::string>> strings(std::string_view k) {
    const toml::node* n = find(k);
    if (!n) return std::nullopt;
    if (!n->is_array()) type_error(key(k), *n, "an array of strings");
    std::vector<std::string> out;
    const toml::array& a = *n->as_array();
    for (std::size_t i = 0; i < a.size(); ++i) out.push_back(as_string(index_key(key(k), i), a[i]));
    return out;
  }

  /// A sub-table.
  const toml::table* table(std::string_view k) {
    const toml::node* n = find(k);
    if (!n) return nullptr;
    if (!n->is_table()) type_error(key(k), *n, "a table");
    return n->as_table();
  }

  /// An array of tables ([[k]] entries).
  std::vector<const toml::table*> tables(std::string_view k) {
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

  [[noreturn]] void fail(std::string_view k, const std::string& problem) const { r_.fail(key(k), t_.get(k), problem); }

 private:
  [[noreturn]] void type_error(const std::string& full, const toml::node& n, const std::string& expected) const {
    r_.fail(full, &n, "expected " + expected + ", got " + type_name(n.type()));
  }

  double as_number(const std::string& full, const toml::node& n) const {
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

  long as_integer(const std::string& full, const toml::node& n) const {
    if (!n.is_integer()) type_error(full, n, "an integer");
    const std::int64_t v = n.as_integer()->get();
    if (v < LONG_MIN || v > LONG_MAX) r_.fail(full, &n, "value is too large");
    return static_cast<long>(v);
  }

  std::string as_string(const std::string& full, const toml::node& n) const {
    if (!n.is_string()) type_error(full, n, "a string");
    return n.as_string()->get();
  }

  const toml::array& sized_array(const std::string& full, const toml::node& n, int dim, const char* what) const {
    const std::string expected = std::to_string(dim) + (dim == 1 ? " value" : " values");
    if (!n.is_array()) type_error(full, n, "an array of " + expected.substr(0, expected.find(' ')) + " " + what);
    const toml::array& a = *n.as_array();
    if (a.size() != static_cast<std::size_t>(dim)) {
      r_.fail(full, &n,
              "expected " + expected + " (dim = " + std::to_string(dim) + "), got " + std::to_string(a.size()));
    }
    return a;
  }

  void reject_unknown_keys() const {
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

  Reader& r_;
  const toml::table& t_;
  std::string prefix_;
  std::vector<std::string_view> allowed_;
};

// ------------------------------------------------------------------------------------------------
// Overrides (--set key=value)

struct PathSegment {
  std::string name;
  std::vector<std::size_t> index;
};

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

std::vector<PathSegment> parse_path(const std::string& path, const std::string& source, const std::string& text) {
  std::vector<PathSegment> out;
  std::size_t i = 0;
  auto bad = [&]() -> void {
    throw CaseError(source, path, 0,
                    "--set " + text + ": malformed key path (expected e.g. time.dt or block[0].origin)");
  };
  while (true) {
    PathSegment seg;
    while (i < path.size() && is_bare_key(std::string_view(&path[i], 1))) seg.name += path[i++];
    if (seg.name.empty()) bad();
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) bad();
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }) || digits.size() > 9)
        bad();
      seg.index.push_back(std::stoul(digits));
      i = close + 1;
    }
    out.push_back(std::move(seg));
    if (i == path.size()) break;
    if (path[i] != '.') bad();
    ++i;
  }
  return out;
}

/// The TOML value of an override: parsed as TOML, or, failing that, a bare word taken as a string.
toml::table parse_override_value(const std::string& value, const std::string& key, const std::string& source,
                                 const std::string& text) {
  try {
    const std::string doc = "v = " + value + "\n";
    toml::table t = toml::parse(std::string_view(doc), std::string_view("--set"));
    if (t.size() == 1 && t.get("v")) return t;
  } catch (const toml::parse_error& e) {
    const bool bare_word = !value.empty() && std::all_of(value.begin(), value.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
             c == '+' || c == '.';
    });
    if (bare_word) {
      toml::table t;
      t.insert_or_assign("v", value);
      return t;
    }
    throw CaseError(source, key, 0, "--set " + text + ": not a TOML value (" + std::string(e.description()) + ")");
  }
  throw CaseError(source, key, 0, "--set " + text + ": not a single TOML value");
}

[[noreturn]] void override_error(const std::string& source, const std::string& key, const std::string& text,
                                 const std::string& problem) {
  throw CaseError(source, key, 0, "--set " + text + ": " + problem);
}

/// Applies one `key=value` to the TOML tree; returns the canonical key path.
Override apply_override(toml::table& root, const std::string& text, const std::string& source) {
  const auto eq = text.find('=');
  const std::string path = trim(std::string_view(text).substr(0, eq == std::string::npos ? text.size() : eq));
  if (eq == std::string::npos || path.empty())
    throw CaseError(source, path, 0, "--set " + text + ": expected key=value");
  const std::vector<PathSegment> segments = parse_path(path, source, text);
  const toml::table parsed = parse_override_value(trim(std::string_view(text).substr(eq + 1)), path, source, text);
  const toml::node& value = *parsed.get("v");

  auto fail = [&](const std::string& key, const std::string& problem) { override_error(source, key, text, problem); };

  toml::table* table = &root;
  std::string key;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const PathSegment& seg = segments[s];
    const bool last = s + 1 == segments.size();
    key = child_key(key, seg.name);
    if (seg.index.empty() && last) {
      value.visit([&](const auto& v) { table->insert_or_assign(seg.name, v); });
      break;
    }
    toml::node* child = table->get(seg.name);
    if (!child) {
      if (!seg.index.empty()) fail(key, "no such array in the case file");
      child = &table->insert_or_assign(seg.name, toml::table{}).first->second;
    }
    for (std::size_t k = 0; k < seg.index.size(); ++k) {
      toml::array* array = child->as_array();
      if (!array) fail(key, "is " + std::string(type_name(child->type())) + ", not an array");
      const std::size_t i = seg.index[k];
      if (i >= array->size())
        fail(index_key(key, i), "no such entry (the array has " + std::to_string(array->size()) + ")");
      key = index_key(key, i);
      if (last && k + 1 == seg.index.size()) {
        value.visit([&](const auto& v) { array->replace(array->cbegin() + static_cast<std::ptrdiff_t>(i), v); });
        return {key, text};
      }
      child = &(*array)[i];
    }
    if (!last) {
      if (child->is_array() && !seg.index.size())
        fail(key, "is an array; name an entry, e.g. " + index_key(key, 0) + "." + segments[s + 1].name);
      if (!child->is_table())
        fail(key, "is " + std::string(type_name(child->type())) + ", so it has no key '" + segments[s + 1].name + "'");
      table = child->as_table();
    }
  }
  return {key, text};
}

// ------------------------------------------------------------------------------------------------
// Conversion

int axis_index(std::string_view name) {
  for (int d = 0; d < 3; ++d)
    if (name == kAxisNames[d]) return d;
  return -1;
}

/// faces and/or box_min/box_max of an initial_velocity or boundary entry.
Selector read_selector(Section& s, int dim) {
  Selector sel;
  if (auto faces = s.strings("faces")) sel.faces = *faces;
  const auto box_min = s.vector("box_min", dim);
  const auto box_max = s.vector("box_max", dim);
  if (box_min && !box_max) s.missing("box_max", " (box_min is given)");
  if (box_max && !box_min) s.missing("box_min", " (box_max is given)");
  if (box_min) {
    sel.has_box = true;
    sel.box_min = *box_min;
    sel.box_max = *box_max;
  }
  return sel;
}

BlockConfig read_block(Reader& r, const toml::table& t, const std::string& prefix, int dim, std::size_t index) {
  Section s(r, t, prefix, {"name", "origin", "count", "placement", "face_volume_fractions"});
  BlockConfig b;
  b.name = s.string("name").value_or("block" + std::to_string(index));
  b.origin = s.required_vector("origin", dim);
  const auto count = s.int_vector("count", dim);
  if (!count) s.missing("count");
  b.count = *count;
  if (const auto p = s.choice("placement", {"node_centred", "cell_centred"}))
    b.placement = *p == 0 ? Placement::NodeCentred : Placement::CellCentred;
  b.face_volume_fractions = s.boolean("face_volume_fractions", true);
  return b;
}

MaterialConfig read_material(Reader& r, Section& top, int dim) {
  const toml::table* t = top.table("material");
  if (!t) top.missing("material");
  const std::vector<std::string_view> dp = {"cohesion", "friction_angle", "dilatancy_angle"};
  const std::vector<std::string_view> pvm = {"yield_stress", "fluidity", "rate_exponent", "softening_modulus",
                                             "strength_reduction_rate"};
  std::vector<std::string_view> allowed = {"model", "density", "young_modulus", "poisson_ratio"};
  allowed.insert(allowed.end(), dp.begin(), dp.end());
  allowed.insert(allowed.end(), pvm.begin(), pvm.end());
  Section s(r, *t, "material", allowed);

  MaterialConfig m;
  const auto model = s.choice("model", {"linear_elastic", "drucker_prager", "perzyna_von_mises"});
  if (!model) s.missing("model");
  m.model = static_cast<MaterialModel>(*model);
  const std::string model_name = *model == 0 ? "linear_elastic" : *model == 1 ? "drucker_prager" : "perzyna_von_mises";
  for (const auto& k : dp)
    if (m.model != MaterialModel::DruckerPrager) s.forbid(k, "not a parameter of " + model_name);
  for (const auto& k : pvm)
    if (m.model != MaterialModel::PerzynaVonMises) s.forbid(k, "not a parameter of " + model_name);

  m.density = s.required_number("density");
  m.young_modulus = s.required_number("young_modulus");
  m.poisson_ratio =
      dim >= 2 ? s.required_number("poisson_ratio", " (required when dim >= 2)") : s.number("poisson_ratio", 0.0);
  if (m.model == MaterialModel::DruckerPrager) {
    m.cohesion = s.required_number("cohesion");
    m.friction_angle = s.required_number("friction_angle") * kDegree;
    m.dilatancy_angle = s.required_number("dilatancy_angle") * kDegree;
  } else if (m.model == MaterialModel::PerzynaVonMises) {
    m.yield_stress = s.required_number("yield_stress");
    m.fluidity = s.required_number("fluidity");
    m.rate_exponent = s.number("rate_exponent", 1.0);
    m.softening_modulus = s.number("softening_modulus", 0.0);
    m.strength_reduction_rate = s.number("strength_reduction_rate", 0.0);
  }
  return m;
}

MethodConfig read_method(Reader& r, Section& top) {
  MethodConfig m;
  const toml::table* t = top.table("method");
  if (!t) return m;
  Section s(r, *t, "method",
            {"name", "kernel", "h_over_dx", "density", "cspm", "update_positions", "xsph_epsilon", "damping",
             "artificial_viscosity", "artificial_stress", "particle_shifting"});
  if (const auto n = s.choice("name", {"standard_sph", "stress_particle_sph"}))
    m.method = *n == 0 ? Method::StandardSph : Method::StressParticleSph;
  m.kernel = s.string("kernel").value_or(m.kernel);
  m.h_over_dx = s.number("h_over_dx", m.h_over_dx);
  if (const auto d = s.choice("density", {"constant", "continuity"}))
    m.density = *d == 0 ? DensityMode::Constant : DensityMode::Continuity;
  m.cspm = s.boolean("cspm", m.cspm);
  // Stress-Particle SPH holds positions fixed so far: that is its default (and only) choice.
  if (m.method == Method::StressParticleSph) m.update_positions = false;
  m.update_positions = s.boolean("update_positions", m.update_positions);
  m.xsph_epsilon = s.number("xsph_epsilon", m.xsph_epsilon);
  m.damping = s.number("damping", m.damping);
  if (const toml::table* av = s.table("artificial_viscosity")) {
    Section a(r, *av, "method.artificial_viscosity", {"alpha", "beta", "sound_speed"});
    m.av_alpha = a.number("alpha", 0.0);
    m.av_beta = a.number("beta", 0.0);
    m.av_sound_speed = a.number("sound_speed", 0.0);
  }
  if (const toml::table* as = s.table("artificial_stress")) {
    Section a(r, *as, "method.artificial_stress", {"epsilon", "exponent"});
    m.artificial_stress.enabled = true;
    m.artificial_stress.epsilon = a.number("epsilon", m.artificial_stress.epsilon);
    m.artificial_stress.exponent = a.number("exponent", m.artificial_stress.exponent);
  }
  if (const toml::table* ps = s.table("particle_shifting")) {
    Section a(r, *ps, "method.particle_shifting", {"coefficient", "max_shift"});
    m.particle_shifting.enabled = true;
    m.particle_shifting.coefficient = a.number("coefficient", m.particle_shifting.coefficient);
    m.particle_shifting.max_shift = a.number("max_shift", m.particle_shifting.max_shift);
  }
  return m;
}

StressPointConfig read_stress_points(Reader& r, Section& top, int dim) {
  StressPointConfig sp;
  if (dim == 1) {  // Dyka's bar: two stress-points per node, on either side (Section 5.2)
    sp.approach = StressPointApproach::Outside;
    sp.configuration = "IIB";
  }
  const toml::table* t = top.table("stress_points");
  if (!t) return sp;
  sp.given = true;
  Section s(r, *t, "stress_points",
            {"approach", "configuration", "offset", "interpolation", "cspm", "motion", "concentration_threshold",
             "motion_filter_distance", "motion_filter_steps", "boundary_adaptation", "adaptation_speed",
             "isolated_adaptation", "xsph"});
  if (const auto a = s.choice("approach", {"inside", "outside"})) {
    sp.approach = *a == 0 ? StressPointApproach::Inside : StressPointApproach::Outside;
    if (!s.has("configuration")) sp.configuration = *a == 0 ? "SP2" : "IIB";
  }
  sp.configuration = s.string("configuration").value_or(sp.configuration);
  sp.offset = s.number("offset", sp.offset);
  if (const auto m = s.choice("interpolation", {"shepard", "average", "mls", "owner_average"}))
    sp.transfer = static_cast<StressPointTransfer>(*m);
  if (const auto c = s.choice("cspm", {"both", "divergence", "velocity_gradient"}))
    sp.cspm = static_cast<StressPointCspm>(*c);
  if (const auto mo = s.choice(
          "motion", {"fixed", "follow_node", "interpolated_velocity", "concentration_criterion", "velocity_vector"})) {
    sp.motion = static_cast<StressPointMotionRule>(*mo);
    sp.motion_given = true;
  }
  sp.concentration_threshold = s.number("concentration_threshold", sp.concentration_threshold);
  sp.motion_filter_distance = s.number("motion_filter_distance", sp.motion_filter_distance);
  if (const auto n = s.integer("motion_filter_steps")) sp.motion_filter_steps = *n;
  sp.boundary_adaptation = s.boolean("boundary_adaptation", sp.boundary_adaptation);
  sp.adaptation_speed = s.number("adaptation_speed", sp.adaptation_speed);
  sp.isolated_adaptation = s.boolean("isolated_adaptation", sp.isolated_adaptation);
  sp.xsph_given = s.has("xsph");
  sp.xsph = s.boolean("xsph", sp.xsph);
  return sp;
}

TimeConfig read_time(Reader& r, Section& top) {
  const toml::table* t = top.table("time");
  if (!t) throw CaseError(r.source(), "time.end_time", 0, "required key is missing" + r.where("time", nullptr).note);
  Section s(r, *t, "time", {"end_time", "dt", "courant", "force_dt", "output_interval", "max_steps"});
  TimeConfig c;
  c.end_time = s.required_number("end_time");
  c.dt = s.number("dt");
  c.courant = s.number("courant", c.courant);
  c.force_dt = s.boolean("force_dt", c.force_dt);
  c.output_interval = s.number("output_interval", c.output_interval);
  if (const auto n = s.integer("max_steps")) {
    if (*n <= 0) s.fail("max_steps", "must be > 0, got " + std::to_string(*n));
    c.max_steps = *n;
  }
  return c;
}

BoundaryGroupConfig read_boundary(Reader& r, const toml::table& t, const std::string& prefix, int dim) {
  Section s(r, t, prefix, {"name", "faces", "box_min", "box_max", "fixed_velocity", "zero_traction", "symmetry"});
  BoundaryGroupConfig b;
  const auto name = s.string("name");
  if (!name) s.missing("name");
  b.name = *name;
  b.select = read_selector(s, dim);
  if (const toml::table* fv = s.table("fixed_velocity")) {
    Section f(r, *fv, s.key("fixed_velocity"), {"x", "y", "z"});
    for (int d = 0; d < 3; ++d)
      if (const auto v = f.number(kAxisNames[d])) b.fixed_velocity.emplace_back(d, *v);
  }
  if (const auto zt = s.strings("zero_traction")) {
    for (std::size_t i = 0; i < zt->size(); ++i) {
      const int axis = axis_index((*zt)[i]);
      if (axis < 0) s.fail("zero_traction", "expected x, y or z, got " + in_quotes((*zt)[i]));
      b.zero_traction.push_back(axis);
    }
  }
  if (const auto sym = s.string("symmetry")) {
    b.symmetry_axis = axis_index(*sym);
    if (b.symmetry_axis < 0) s.fail("symmetry", "expected x, y or z, got " + in_quotes(*sym));
  }
  return b;
}

CaseConfig convert(Reader& r, const toml::table& root, const std::string& default_name) {
  Section top(r, root, "",
              {"name", "dim", "dx", "block", "material", "method", "stress_points", "time", "gravity",
               "initial_velocity", "boundary", "wall", "probe"});
  CaseConfig c;
  c.source = r.source();
  c.name = top.string("name").value_or(default_name);
  const long dim = top.required_integer("dim");
  if (dim < 1 || dim > 3) top.fail("dim", "must be 1, 2 or 3, got " + std::to_string(dim));
  c.dim = static_cast<int>(dim);
  c.dx = top.required_number("dx");

  const auto blocks = top.tables("block");
  if (blocks.empty()) {
    if (top.has("block")) top.fail("block", "at least one [[block]] is required");
    top.missing("block", " (at least one [[block]])");
  }
  for (std::size_t i = 0; i < blocks.size(); ++i)
    c.blocks.push_back(read_block(r, *blocks[i], index_key("block", i), c.dim, i));

  c.material = read_material(r, top, c.dim);
  c.method = read_method(r, top);
  c.stress_points = read_stress_points(r, top, c.dim);
  if (!c.stress_points.motion_given && c.method.update_positions)
    c.stress_points.motion = c.stress_points.approach == StressPointApproach::Outside
                                 ? StressPointMotionRule::FollowNode
                                 : StressPointMotionRule::InterpolatedVelocity;
  c.time = read_time(r, top);

  if (const toml::table* g = top.table("gravity")) {
    Section s(r, *g, "gravity", {"acceleration", "ramp_time"});
    c.gravity.acceleration = s.required_vector("acceleration", c.dim);
    c.gravity.ramp_time = s.number("ramp_time", 0.0);
  }

  const auto ivs = top.tables("initial_velocity");
  for (std::size_t i = 0; i < ivs.size(); ++i) {
    Section s(r, *ivs[i], index_key("initial_velocity", i), {"faces", "box_min", "box_max", "velocity"});
    InitialVelocityConfig iv;
    iv.select = read_selector(s, c.dim);
    iv.velocity = s.required_vector("velocity", c.dim);
    c.initial_velocity.push_back(iv);
  }

  const auto bcs = top.tables("boundary");
  for (std::size_t i = 0; i < bcs.size(); ++i)
    c.boundaries.push_back(read_boundary(r, *bcs[i], index_key("boundary", i), c.dim));

  const auto walls = top.tables("wall");
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const std::string prefix = index_key("wall", i);
    Section s(r, *walls[i], prefix,
              {"name", "points", "layers", "beta_max", "repulsive_force", "repulsive_sound_speed"});
    WallConfig w;
    w.name = s.string("name").value_or("wall" + std::to_string(i));
    if (c.dim != 2)
      s.fail("points", "dummy-node walls are implemented in 2D only (dim = " + std::to_string(c.dim) + ")");
    const auto pts = s.points("points", 2, 2);
    if (!pts) s.missing("points", " (a polyline [[x0, y0], [x1, y1], ...], material on its left)");
    for (const auto& p : *pts) w.points.push_back({p[0], p[1]});
    if (const auto l = s.integer("layers")) {
      if (*l < 1 || *l > 10) s.fail("layers", "must be in [1, 10], got " + std::to_string(*l));
      w.layers = static_cast<int>(*l);
    }
    w.beta_max = s.number("beta_max", w.beta_max);
    w.repulsive_force = s.boolean("repulsive_force", w.repulsive_force);
    w.repulsive_sound_speed = s.number("repulsive_sound_speed", w.repulsive_sound_speed);
    c.walls.push_back(w);
  }

  const auto probes = top.tables("probe");
  for (std::size_t i = 0; i < probes.size(); ++i) {
    Section s(r, *probes[i], index_key("probe", i), {"name", "field", "set", "point"});
    ProbeConfig p;
    const auto name = s.string("name");
    if (!name) s.missing("name");
    p.name = *name;
    const auto field = s.string("field");
    if (!field) s.missing("field");
    p.field = *field;
    p.set = s.string("set").value_or("nodes");
    p.point = s.required_vector("point", c.dim);
    c.probes.push_back(p);
  }
  return c;
}

// ------------------------------------------------------------------------------------------------
// Validation

void validate_selector(const Selector& sel, const std::string& prefix, int dim,
                       const std::function<void(const std::string&, const std::string&)>& fail) {
  if (sel.faces.empty() && !sel.has_box) fail(prefix, "no nodes selected: give faces and/or box_min/box_max");
  const std::vector<std::string_view> all_faces = {"x-", "x+", "y-", "y+", "z-", "z+"};
  const std::vector<std::string_view> faces(all_faces.begin(), all_faces.begin() + 2 * dim);
  std::set<std::string> seen;
  for (const auto& f : sel.faces) {
    const auto it = std::find(all_faces.begin(), all_faces.end(), f);
    if (it == all_faces.end())
      fail(prefix + ".faces", "unknown face " + in_quotes(f) + "; expected one of " + join(faces));
    if (it - all_faces.begin() >= 2 * dim)
      fail(prefix + ".faces", "face " + in_quotes(f) + " does not exist when dim = " + std::to_string(dim));
    if (!seen.insert(f).second) fail(prefix + ".faces", "face " + in_quotes(f) + " is listed twice");
  }
  if (sel.has_box) {
    for (int d = 0; d < dim; ++d) {
      if (!std::isfinite(sel.box_min[d]) || !std::isfinite(sel.box_max[d]))
        fail(prefix + ".box_min", "box corners must be finite");
      if (sel.box_min[d] > sel.box_max[d])
        fail(prefix + ".box_max", "must be >= box_min along each axis; box_min = " + fmt_vec(sel.box_min, dim) +
                                      ", box_max = " + fmt_vec(sel.box_max, dim));
    }
  }
}

bool is_probe_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

void validate(const CaseConfig& c, const Locator& where) {
  const std::string source = c.source.empty() ? "<case>" : c.source;
  auto fail = [&](const std::string& key, const std::string& problem) {
    const Where w = where(key);
    throw CaseError(source, key, w.line, problem + w.note);
  };
  auto positive = [&](const std::string& key, double v) {
    if (!(v > 0) || !std::isfinite(v)) fail(key, "must be > 0, got " + fmt(v));
  };
  auto non_negative = [&](const std::string& key, double v) {
    if (!(v >= 0) || !std::isfinite(v)) fail(key, "must be >= 0, got " + fmt(v));
  };
  auto in_closed = [&](const std::string& key, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) fail(key, "must be in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
  };
  auto finite = [&](const std::string& key, double v) {
    if (!std::isfinite(v)) fail(key, "must be finite, got " + fmt(v));
  };

  if (c.name.empty()) fail("name", "must not be empty");
  if (c.name.find('/') != std::string::npos || c.name.find('\\') != std::string::npos)
    fail("name", "must not contain a path separator, got " + in_quotes(c.name));
  if (c.dim < 1 || c.dim > 3) fail("dim", "must be 1, 2 or 3, got " + std::to_string(c.dim));
  const int dim = c.dim;
  positive("dx", c.dx);

  // Blocks
  if (c.blocks.empty()) fail("block", "at least one [[block]] is required");
  std::set<std::string> block_names;
  for (std::size_t i = 0; i < c.blocks.size(); ++i) {
    const BlockConfig& b = c.blocks[i];
    const std::string p = index_key("block", i);
    if (b.name.empty()) fail(p + ".name", "must not be empty");
    if (!block_names.insert(b.name).second) fail(p + ".name", "duplicate block name " + in_quotes(b.name));
    for (int d = 0; d < dim; ++d) finite(p + ".origin", b.origin[d]);
    bool any_two = false;
    for (int d = 0; d < dim; ++d) {
      if (b.count[d] < 1) fail(p + ".count", "must be >= 1 along each axis, got " + fmt_vec(b.count, dim));
      any_two = any_two || b.count[d] >= 2;
    }
    if (!any_two) fail(p + ".count", "needs >= 2 nodes along at least one axis, got " + fmt_vec(b.count, dim));
  }

  // Material
  const MaterialConfig& m = c.material;
  positive("material.density", m.density);
  positive("material.young_modulus", m.young_modulus);
  if (!(m.poisson_ratio > -1 && m.poisson_ratio < 0.5))
    fail("material.poisson_ratio", "must be in (-1, 0.5), got " + fmt(m.poisson_ratio));
  if (m.model == MaterialModel::DruckerPrager) {
    non_negative("material.cohesion", m.cohesion);
    if (!(m.friction_angle >= 0 && m.friction_angle < 0.5 * kPi))
      fail("material.friction_angle", "must be in [0, 90) degrees, got " + fmt(m.friction_angle / kDegree));
    if (!(m.dilatancy_angle >= 0 && m.dilatancy_angle <= m.friction_angle))
      fail("material.dilatancy_angle", "must be in [0, friction_angle] = [0, " + fmt(m.friction_angle / kDegree) +
                                           "] degrees, got " + fmt(m.dilatancy_angle / kDegree));
  } else if (m.model == MaterialModel::PerzynaVonMises) {
    positive("material.yield_stress", m.yield_stress);
    positive("material.fluidity", m.fluidity);
    if (!(m.rate_exponent >= 1) || !std::isfinite(m.rate_exponent))
      fail("material.rate_exponent", "must be >= 1, got " + fmt(m.rate_exponent));
    finite("material.softening_modulus", m.softening_modulus);
    non_negative("material.strength_reduction_rate", m.strength_reduction_rate);
  }

  // Method
  const MethodConfig& me = c.method;
  if (me.kernel != "cubic_spline" && me.kernel != "wendland_c2")
    fail("method.kernel", "expected one of cubic_spline, wendland_c2; got " + in_quotes(me.kernel));
  in_closed("method.h_over_dx", me.h_over_dx, 0.5, 3.0);
  in_closed("method.xsph_epsilon", me.xsph_epsilon, 0.0, 1.0);
  non_negative("method.damping", me.damping);
  non_negative("method.artificial_viscosity.alpha", me.av_alpha);
  non_negative("method.artificial_viscosity.beta", me.av_beta);
  non_negative("method.artificial_viscosity.sound_speed", me.av_sound_speed);

  if (me.artificial_stress.enabled) {
    if (me.method != Method::StandardSph)
      fail("method.artificial_stress", "is a Standard SPH treatment (Stress-Particle SPH needs none)");
    if (dim != 2) fail("method.artificial_stress", "is implemented in 2D only");
    positive("method.artificial_stress.epsilon", me.artificial_stress.epsilon);
    positive("method.artificial_stress.exponent", me.artificial_stress.exponent);
  }
  if (me.particle_shifting.enabled) {
    if (me.method != Method::StandardSph) fail("method.particle_shifting", "is implemented for Standard SPH only");
    if (dim != 2) fail("method.particle_shifting", "is implemented in 2D only");
    if (!me.update_positions) fail("method.particle_shifting", "needs method.update_positions = true");
    positive("method.particle_shifting.coefficient", me.particle_shifting.coefficient);
    in_closed("method.particle_shifting.max_shift", me.particle_shifting.max_shift, 0.0, 1.0);
  }

  // Walls
  for (std::size_t i = 0; i < c.walls.size(); ++i) {
    const WallConfig& w = c.walls[i];
    const std::string p = index_key("wall", i);
    for (std::size_t k = 0; k + 1 < w.points.size(); ++k)
      if (w.points[k] == w.points[k + 1])
        fail(p + ".points", "points " + std::to_string(k) + " and " + std::to_string(k + 1) + " coincide");
    if (!(w.beta_max >= 1 && w.beta_max <= 10))
      fail(p + ".beta_max", "must be in [1, 10] (the literature uses 1.5-2), got " + fmt(w.beta_max));
    non_negative(p + ".repulsive_sound_speed", w.repulsive_sound_speed);
    if (me.cspm) fail(p, "dummy-node walls are not combined with method.cspm (CSPM is for node boundary conditions)");
    if (w.layers * c.dx < 2 * me.h_over_dx * c.dx * (1 - 1e-9))
      fail(p + ".layers", std::to_string(w.layers) + " layers of dx do not cover the kernel support 2h = " +
                              fmt(2 * me.h_over_dx * c.dx) + " m; use at least " +
                              std::to_string(static_cast<int>(std::ceil(2 * me.h_over_dx - 1e-9))));
  }

  // Stress-points
  const StressPointConfig& sp = c.stress_points;
  if (me.method == Method::StressParticleSph) {
    const bool inside = sp.approach == StressPointApproach::Inside;
    const std::vector<std::string_view> inside_names = {"SP1", "SP2", "SP3", "SP2_reflected", "SP4"};
    const std::vector<std::string_view> outside_names = {"IA", "IB", "IIA", "IIB", "IIC", "IID", "IIIA"};
    const auto& names = inside ? inside_names : outside_names;
    if (std::find(names.begin(), names.end(), sp.configuration) == names.end())
      fail("stress_points.configuration", std::string("expected one of ") + join(names) + " for the " +
                                              (inside ? "inside" : "outside") + " approach; got " +
                                              in_quotes(sp.configuration));
    if (inside && dim == 1)
      fail("stress_points.approach", "the inside approach is defined in 2D only; 1D bars use \"outside\"");
    if (!inside && dim == 1 && sp.configuration == "IIIA")
      fail("stress_points.configuration", "IIIA (three stress-points per node) is defined in 2D only");
    if (dim == 3) fail("stress_points", "stress-point layouts are defined in 1D and 2D only (the thesis has no 3D)");
    if (!(sp.offset > 0 && sp.offset <= 0.5))
      fail("stress_points.offset",
           "must satisfy 0 < offset <= 0.5 (r = offset dx, Eq. (4.138)); got " + fmt(sp.offset));
    if (me.update_positions && sp.motion == StressPointMotionRule::Fixed)
      fail("stress_points.motion",
           "\"fixed\" contradicts method.update_positions = true; use \"follow_node\" or "
           "\"interpolated_velocity\"");
    if (!me.update_positions && sp.motion != StressPointMotionRule::Fixed)
      fail("stress_points.motion", "stress-points move only with method.update_positions = true");
    const bool owned_motion = sp.motion == StressPointMotionRule::FollowNode ||
                              sp.motion == StressPointMotionRule::ConcentrationCriterion ||
                              sp.motion == StressPointMotionRule::VelocityVector;
    if (inside && owned_motion)
      fail("stress_points.motion", "\"" + std::string(to_string(sp.motion)) +
                                       "\" needs the outside approach (inside stress-points have no owner node)");
    if (sp.motion == StressPointMotionRule::VelocityVector &&
        (dim != 2 || (sp.configuration != "IIA" && sp.configuration != "IIB" && sp.configuration != "IIC" &&
                      sp.configuration != "IID")))
      fail("stress_points.motion", "velocity_vector needs 2D and two stress-points per node (IIA, IIB, IIC or IID)");
    const bool interpolated_motion = sp.motion == StressPointMotionRule::InterpolatedVelocity ||
                                     sp.motion == StressPointMotionRule::ConcentrationCriterion;
    if (sp.xsph_given && sp.xsph && !(interpolated_motion && me.xsph_epsilon > 0))
      fail("stress_points.xsph",
           "moves the stress-points with the nodes' XSPH velocity, interpolated; it needs method.xsph_epsilon > 0 "
           "and motion = \"interpolated_velocity\" or \"concentration_criterion\" (the other motions place the "
           "stress-points from their owner node)");
    if (!(sp.concentration_threshold > 0 && sp.concentration_threshold <= 1))
      fail("stress_points.concentration_threshold", "must be in (0, 1]; got " + fmt(sp.concentration_threshold));
    if (!(sp.motion_filter_distance >= 0) || !std::isfinite(sp.motion_filter_distance))
      fail("stress_points.motion_filter_distance",
           "must be >= 0 (in units of dx); got " + fmt(sp.motion_filter_distance));
    if (sp.motion_filter_steps < 1)
      fail("stress_points.motion_filter_steps", "must be >= 1; got " + std::to_string(sp.motion_filter_steps));
    if (!(sp.adaptation_speed >= 0) || !std::isfinite(sp.adaptation_speed))
      fail("stress_points.adaptation_speed", "must be >= 0 [m/s]; got " + fmt(sp.adaptation_speed));
    if (inside && sp.transfer == StressPointTransfer::OwnerAverage)
      fail("stress_points.interpolation",
           "owner_average needs the outside approach (inside stress-points have no owner)");
  } else if (sp.given) {
    fail("stress_points", "only used with method.name = \"stress_particle_sph\"");
  }

  // Time
  const TimeConfig& t = c.time;
  positive("time.end_time", t.end_time);
  if (t.dt) positive("time.dt", *t.dt);
  if (!(t.courant > 0 && t.courant <= 1)) fail("time.courant", "must be in (0, 1], got " + fmt(t.courant));
  non_negative("time.output_interval", t.output_interval);
  if (t.max_steps != -1 && t.max_steps <= 0)
    fail("time.max_steps", "must be > 0 (or -1: unlimited), got " + std::to_string(t.max_steps));

  // Gravity
  for (int d = 0; d < dim; ++d) finite("gravity.acceleration", c.gravity.acceleration[d]);
  non_negative("gravity.ramp_time", c.gravity.ramp_time);

  // Initial velocities
  for (std::size_t i = 0; i < c.initial_velocity.size(); ++i) {
    const std::string p = index_key("initial_velocity", i);
    validate_selector(c.initial_velocity[i].select, p, dim, fail);
    for (int d = 0; d < dim; ++d) finite(p + ".velocity", c.initial_velocity[i].velocity[d]);
  }

  // Boundaries
  std::set<std::string> boundary_names;
  for (std::size_t i = 0; i < c.boundaries.size(); ++i) {
    const BoundaryGroupConfig& b = c.boundaries[i];
    const std::string p = index_key("boundary", i);
    if (b.name.empty()) fail(p + ".name", "must not be empty");
    if (!boundary_names.insert(b.name).second) fail(p + ".name", "duplicate boundary name " + in_quotes(b.name));
    validate_selector(b.select, p, dim, fail);
    if (b.fixed_velocity.empty() && b.zero_traction.empty() && b.symmetry_axis < 0)
      fail(p, "no condition given: set fixed_velocity, zero_traction and/or symmetry");
    std::set<int> fixed;
    for (const auto& [axis, v] : b.fixed_velocity) {
      const std::string k = axis_key(p + ".fixed_velocity", axis);
      if (axis < 0 || axis >= dim) fail(k, "no such velocity component when dim = " + std::to_string(dim));
      if (!fixed.insert(axis).second) fail(k, "component given twice");
      finite(k, v);
    }
    std::set<int> traction;
    for (const int axis : b.zero_traction) {
      if (axis < 0 || axis >= dim)
        fail(p + ".zero_traction", "component " + std::string(axis >= 0 && axis < 3 ? kAxisNames[axis] : "?") +
                                       " does not exist when dim = " + std::to_string(dim));
      if (!traction.insert(axis).second)
        fail(p + ".zero_traction", "component " + std::string(kAxisNames[axis]) + " is listed twice");
    }
    if (b.symmetry_axis < -1 || b.symmetry_axis >= dim)
      fail(p + ".symmetry", "no such axis when dim = " + std::to_string(dim));
  }

  // Probes: field -> smallest dim it exists in.
  const std::vector<std::pair<std::string_view, int>> fields = {
      {"ux", 1}, {"uy", 2}, {"uz", 3}, {"sxx", 1},    {"syy", 2},    {"szz", 2},    {"sxy", 2}, {"eps_p", 1},
      {"x", 1},  {"y", 2},  {"z", 3},  {"disp_x", 1}, {"disp_y", 2}, {"disp_z", 3}, {"disp", 1}};
  std::set<std::string> probe_names;
  for (std::size_t i = 0; i < c.probes.size(); ++i) {
    const ProbeConfig& pr = c.probes[i];
    const std::string p = index_key("probe", i);
    if (!is_probe_name(pr.name))
      fail(p + ".name", "must match [A-Za-z0-9_]+ (a CSV column), got " + in_quotes(pr.name));
    if (!probe_names.insert(pr.name).second) fail(p + ".name", "duplicate probe name " + in_quotes(pr.name));
    const auto f = std::find_if(fields.begin(), fields.end(), [&](const auto& e) { return e.first == pr.field; });
    if (f == fields.end()) {
      std::vector<std::string_view> names;
      for (const auto& e : fields)
        if (e.second <= dim) names.push_back(e.first);
      fail(p + ".field", "unknown field " + in_quotes(pr.field) + "; expected one of " + join(names));
    }
    if (f->second > dim)
      fail(p + ".field", "field " + in_quotes(pr.field) + " does not exist when dim = " + std::to_string(dim));
    if (pr.set != "nodes" && pr.set != "stress_points")
      fail(p + ".set", "expected one of nodes, stress_points; got " + in_quotes(pr.set));
    if (pr.set == "stress_points" && me.method != Method::StressParticleSph)
      fail(p + ".set", "stress_points exist only with method.name = stress_particle_sph");
    for (int d = 0; d < dim; ++d) finite(p + ".point", pr.point[d]);
  }
}

std::string default_case_name(const std::string& source_name) {
  const std::string stem = std::filesystem::path(source_name).stem().string();
  return stem.empty() ? source_name : stem;
}

}  // namespace

void validate_case(const CaseConfig& config) {
  validate(config, [](const std::string&) { return Where{}; });
}

CaseConfig parse_case_string(const std::string& toml_text, const std::string& source_name,
                             const std::vector<std::string>& overrides) {
  if (source_name.empty()) return parse_case_string(toml_text, "<string>", overrides);
  toml::table root;
  try {
    root = toml::parse(std::string_view(toml_text), std::string_view(source_name));
  } catch (const toml::parse_error& e) {
    throw CaseError(source_name, "", line_of(e.source()), std::string(e.description()));
  }
  std::vector<Override> applied;
  for (const auto& text : overrides) applied.push_back(apply_override(root, text, source_name));

  Reader reader(source_name, std::move(applied));
  const CaseConfig config = convert(reader, root, default_case_name(source_name));
  validate(config, [&](const std::string& key) { return reader.lookup(key); });
  return config;
}

CaseConfig parse_case_file(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  const std::string source = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw CaseError(source, "", 0, "no such case file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseError(source, "", 0, "cannot open the case file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw CaseError(source, "", 0, "cannot read the case file");
  return parse_case_string(text.str(), source, overrides);
}

}  // namespace spsph::io
