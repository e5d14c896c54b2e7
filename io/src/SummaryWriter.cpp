#include <spsph/io/AtomicFile.hpp>
#include <spsph/io/SummaryWriter.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace spsph::io {

namespace {

using Json = nlohmann::ordered_json;  // keeps the members in the order written

/// The fixed top-level members, in file order, before the extra strings: the one place to add a
/// member to summary.json (add it to RunSummary and here; writing and reading follow this list).
template <class Summary, class Member>
void for_each_fixed_member(Summary& s, Member&& member) {
  member("case", s.case_name);
  member("backend", s.backend);
  member("threads", s.threads);
  member("n_nodes", s.n_nodes);
  member("n_stress_points", s.n_stress_points);
  member("steps", s.steps);
  member("final_time", s.final_time);
  member("wall_seconds", s.wall_seconds);
  member("node_steps_per_s", s.node_steps_per_s);
}

constexpr const char* metrics_key = "metrics";
constexpr const char* series_key = "series";

// ---- values -------------------------------------------------------------------------------------

Json to_json_value(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }  // JSON has no NaN or inf
template <class T>
Json to_json_value(const T& v) {
  return Json(v);
}

[[noreturn]] void fail(const std::string& problem) { throw std::runtime_error("summary.json: " + problem); }

void from_json_value(const Json& j, const std::string& key, double& out) {
  if (j.is_null())
    out = std::numeric_limits<double>::quiet_NaN();
  else if (j.is_number())
    out = j.get<double>();
  else
    fail("'" + key + "' is not a number or null");
}
void from_json_value(const Json& j, const std::string& key, std::string& out) {
  if (!j.is_string()) fail("'" + key + "' is not a string");
  out = j.get<std::string>();
}
template <class Integer, std::enable_if_t<std::is_integral_v<Integer>, int> = 0>
void from_json_value(const Json& j, const std::string& key, Integer& out) {
  if (!j.is_number_integer()) fail("'" + key + "' is not an integer");
  const auto max = static_cast<std::uint64_t>(std::numeric_limits<Integer>::max());
  bool fits = false;
  if (j.is_number_unsigned()) {
    fits = j.get<std::uint64_t>() <= max;
  } else {
    const auto v = j.get<std::int64_t>();
    fits = v >= 0 ? static_cast<std::uint64_t>(v) <= max
                  : std::is_signed_v<Integer> && v >= static_cast<std::int64_t>(std::numeric_limits<Integer>::min());
  }
  if (!fits) fail("'" + key + "' is out of range");
  out = j.get<Integer>();
}

// ---- layout -------------------------------------------------------------------------------------

/// Strings with invalid UTF-8 (a path from a foreign file system) get U+FFFD instead of failing.
std::string dump_leaf(const Json& v) { return v.dump(-1, ' ', false, Json::error_handler_t::replace); }

/// One member per line, objects indented by two spaces, arrays on one line (the free surface has
/// hundreds of numbers). Keys, strings and numbers are nlohmann's.
void append_layout(std::string& out, const Json& v, int indent) {
  if (v.is_object() && !v.empty()) {
    out += "{";
    const char* separator = "\n";
    for (auto it = v.begin(); it != v.end(); ++it) {
      out += separator + std::string(static_cast<std::size_t>(indent) + 2, ' ') + dump_leaf(Json(it.key())) + ": ";
      append_layout(out, it.value(), indent + 2);
      separator = ",\n";
    }
    out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "}";
  } else if (v.is_array()) {
    out += "[";
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (k > 0) out += ", ";
      append_layout(out, v[k], indent);
    }
    out += "]";
  } else {
    out += dump_leaf(v);  // also the empty object, "{}"
  }
}

}  // namespace

std::string summary_json(const RunSummary& s) {
  Json doc = Json::object();
  for_each_fixed_member(s, [&doc](const char* key, const auto& value) { doc[key] = to_json_value(value); });
  for (const auto& [key, value] : s.extra_strings) {
    if (doc.contains(key) || key == metrics_key || key == series_key) fail("key '" + key + "' given twice");
    doc[key] = value;
  }
  Json& metrics = doc[metrics_key] = Json::object();
  for (const auto& [name, value] : s.metrics) {
    if (metrics.contains(name)) fail("metric '" + name + "' given twice");
    metrics[name] = to_json_value(value);
  }
  if (!s.series.empty()) {
    Json& series = doc[series_key] = Json::object();
    for (const auto& [name, values] : s.series) {
      if (series.contains(name)) fail("series '" + name + "' given twice");
      Json& list = series[name] = Json::array();
      for (const double v : values) list.push_back(to_json_value(v));
    }
  }
  std::string out;
  append_layout(out, doc, 0);
  return out + "\n";
}

void write_summary_json(const std::filesystem::path& file, const RunSummary& summary) {
  write_file_atomically(file, summary_json(summary));
}

RunSummary parse_summary_json(const std::string& text) {
  Json doc;
  try {
    doc = Json::parse(text);
  } catch (const Json::parse_error& e) {
    fail(std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) fail("not a JSON object");
  RunSummary s;
  std::vector<std::string> fixed;
  for_each_fixed_member(s, [&](const char* key, auto& value) {
    if (!doc.contains(key)) fail(std::string("no '") + key + "'");
    from_json_value(doc.at(key), key, value);
    fixed.emplace_back(key);
  });
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    const std::string& key = it.key();
    if (std::find(fixed.begin(), fixed.end(), key) != fixed.end()) continue;
    if (key == metrics_key) {
      if (!it->is_object()) fail("'metrics' is not an object");
      for (auto m = it->begin(); m != it->end(); ++m)
        from_json_value(m.value(), "metrics." + m.key(), s.metrics.emplace_back(m.key(), 0.0).second);
    } else if (key == series_key) {
      if (!it->is_object()) fail("'series' is not an object");
      for (auto m = it->begin(); m != it->end(); ++m) {
        if (!m->is_array()) fail("'series." + m.key() + "' is not an array");
        auto& values = s.series.emplace_back(m.key(), std::vector<double>{}).second;
        for (const Json& v : *m) from_json_value(v, "series." + m.key(), values.emplace_back());
      }
    } else {
      from_json_value(it.value(), key, s.extra_strings.emplace_back(key, std::string()).second);
    }
  }
  if (!doc.contains(metrics_key)) fail("no 'metrics'");
  return s;
}

RunSummary read_summary_json(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + file.string() + "'");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    return parse_summary_json(text);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

}  // namespace spsph::io
