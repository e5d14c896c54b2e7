#pragma once
// Name tables: one table per closed choice of a case file, so that parsing, to_string and the
// "expected one of ..." lists of error messages all read the same spellings, in the same order.
//
// A table is a std::array of entries that each have a `name` (the case-file spelling); Named<T>
// pairs it with an enum value. Entries are listed in the order messages list them.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace spsph::io {

/// One entry of a name table: an enum value and its case-file spelling.
template <class T>
struct Named {
  T value;
  const char* name;
};

/// An entry of a choice that CaseConfig keeps as a string (e.g. method.kernel).
struct Spelling {
  const char* name;
};

/// The entry of `table` spelled `name`; nullptr if there is none.
template <class Entry, std::size_t N>
constexpr const Entry* find_name(const std::array<Entry, N>& table, std::string_view name) {
  for (const auto& e : table)
    if (name == e.name) return &e;
  return nullptr;
}

/// The value spelled `name`, if `table` has it.
template <class T, std::size_t N>
constexpr std::optional<T> parse_name(const std::array<Named<T>, N>& table, std::string_view name) {
  if (const auto* e = find_name(table, name)) return e->value;
  return std::nullopt;
}

/// The spelling of `value`; `fallback` for a value missing from the table (a cast integer).
template <class T, std::size_t N>
constexpr const char* name_of(const std::array<Named<T>, N>& table, T value, const char* fallback = "unknown") {
  for (const auto& e : table)
    if (e.value == value) return e.name;
  return fallback;
}

/// "a, b, c": the names of the entries for which keep(entry) holds, in table order.
template <class Entry, std::size_t N, class Keep>
std::string name_list(const std::array<Entry, N>& table, Keep keep) {
  std::string out;
  for (const auto& e : table) {
    if (!keep(e)) continue;
    if (!out.empty()) out += ", ";
    out += e.name;
  }
  return out;
}

/// "a, b, c": every name of `table`.
template <class Entry, std::size_t N>
std::string name_list(const std::array<Entry, N>& table) {
  return name_list(table, [](const Entry&) { return true; });
}

}  // namespace spsph::io
