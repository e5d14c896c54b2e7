// --set key=value: a dotted key path (array entries as `boundary[0].name`) and a TOML value.

#include "CaseOverrides.hpp"

#include "TomlNesting.hpp"

#include <algorithm>
#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

namespace spsph::io::detail {

namespace {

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
    if (out.size() > kMaxTomlNesting)
      throw CaseError(source, "", 0,
                      "--set " + text.substr(0, 60) + "...: key path nested more than " +
                          std::to_string(kMaxTomlNesting) + " levels deep");
    if (i == path.size()) break;
    if (path[i] != '.') bad();
    ++i;
  }
  return out;
}

/// The TOML value of an override: parsed as TOML, or, failing that, a bare word taken as a string.
toml::table parse_override_value(const std::string& value, const std::string& key, const std::string& source,
                                 const std::string& text) {
  const std::string doc = "v = " + value + "\n";
  if (line_nested_deeper_than(doc, kMaxTomlNesting))
    throw CaseError(source, key, 0,
                    "--set " + text.substr(0, 60) + (text.size() > 60 ? "..." : "") + ": value nested more than " +
                        std::to_string(kMaxTomlNesting) + " levels deep");
  try {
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

}  // namespace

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

}  // namespace spsph::io::detail
