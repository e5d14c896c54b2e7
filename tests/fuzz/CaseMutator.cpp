#include "CaseMutator.hpp"

#include <array>
#include <cctype>
#include <sstream>
#include <utility>
#include <vector>

namespace spsph::fuzz {

namespace {

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

/// A line as a description quotes it (absurdly long lines shortened).
std::string quoted(const std::string& line) { return line.size() > 60 ? line.substr(0, 57) + "..." : line; }

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

/// A region [begin, end) of a line.
struct Span {
  std::size_t begin, end;
};

bool is_key_line(const std::string& l) {
  const auto first = l.find_first_not_of(" \t");
  return first != std::string::npos && l[first] != '#' && l[first] != '[' && l.find('=') != std::string::npos;
}

/// Numbers in the value part of a key line (after '=', outside strings and comments).
std::vector<Span> number_tokens(const std::string& l) {
  std::vector<Span> out;
  const auto eq = l.find('=');
  if (!is_key_line(l)) return out;
  bool in_string = false;
  for (std::size_t i = eq + 1; i < l.size(); ++i) {
    const char c = l[i];
    if (c == '"') in_string = !in_string;
    if (in_string) continue;
    if (c == '#') break;
    const bool starts =
        std::isdigit(static_cast<unsigned char>(c)) ||
        ((c == '-' || c == '+') && i + 1 < l.size() && std::isdigit(static_cast<unsigned char>(l[i + 1])));
    if (!starts) continue;
    std::size_t j = i + 1;
    while (j < l.size() &&
           (std::isdigit(static_cast<unsigned char>(l[j])) || l[j] == '.' || l[j] == 'e' || l[j] == 'E' ||
            l[j] == '_' || ((l[j] == '-' || l[j] == '+') && (l[j - 1] == 'e' || l[j - 1] == 'E'))))
      ++j;
    out.push_back({i, j});
    i = j - 1;
  }
  return out;
}

/// Quoted strings in the value part of a key line (without the quotes).
std::vector<Span> string_tokens(const std::string& l) {
  std::vector<Span> out;
  if (!is_key_line(l)) return out;
  for (std::size_t i = l.find('=') + 1; i < l.size(); ++i) {
    if (l[i] == '#') break;
    if (l[i] != '"') continue;
    const auto close = l.find('"', i + 1);
    if (close == std::string::npos) break;
    out.push_back({i + 1, close});
    i = close;
  }
  return out;
}

/// The key of a key line.
Span key_token(const std::string& l) {
  const auto b = l.find_first_not_of(" \t");
  auto e = l.find('=');
  while (e > b && (l[e - 1] == ' ' || l[e - 1] == '\t')) --e;
  return {b, e};
}

constexpr std::array<const char*, 22> kExtremeNumbers = {"0",
                                                         "-1",
                                                         "1e308",
                                                         "-1e308",
                                                         "nan",
                                                         "inf",
                                                         "-inf",
                                                         "9223372036854775807",
                                                         "-9223372036854775808",
                                                         "2147483647",
                                                         "2147483648",
                                                         "4294967296",
                                                         "1e9",
                                                         "-4.29e9",
                                                         "2e9",
                                                         "1e-308",
                                                         "0.0",
                                                         "1",
                                                         "100",
                                                         "1e-9",
                                                         "1e20",
                                                         "-0.0"};

constexpr std::array<const char*, 8> kWrongTypes = {"\"abc\"", "\"1.0\"", "true",       "[]",
                                                    "{}",      "[1, 2]",  "1979-05-27", "'x'"};

}  // namespace

Mutant CaseMutator::mutate(const std::string& original) {
  Mutant m;
  m.text = original;
  const std::size_t count = one_in(20) ? 3 : one_in(4) ? 2 : 1;
  for (std::size_t n = 0; n < count; ++n) {
    auto lines = split_lines(m.text);
    if (lines.empty()) lines.push_back("");
    std::vector<std::size_t> key_lines, number_lines, string_lines, header_lines;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (is_key_line(lines[i])) key_lines.push_back(i);
      if (!number_tokens(lines[i]).empty()) number_lines.push_back(i);
      if (!string_tokens(lines[i]).empty()) string_lines.push_back(i);
      const auto first = lines[i].find_first_not_of(" \t");
      if (first != std::string::npos && lines[i][first] == '[') header_lines.push_back(i);
    }
    auto pick = [&](const std::vector<std::size_t>& v) { return v.empty() ? below(lines.size()) : v[below(v.size())]; };
    std::string what;
    const std::size_t kind = below(100);
    if (kind < 30 && !number_lines.empty()) {  // a number to an extreme value
      const std::size_t i = pick(number_lines);
      const auto tokens = number_tokens(lines[i]);
      const Span t = tokens[below(tokens.size())];
      const std::string v = kExtremeNumbers[below(kExtremeNumbers.size())];
      what = "line " + std::to_string(i + 1) + ": " + lines[i].substr(t.begin, t.end - t.begin) + " -> " + v;
      lines[i].replace(t.begin, t.end - t.begin, v);
    } else if (kind < 40) {  // delete a line
      const std::size_t i = pick(key_lines);
      what = "deleted line " + std::to_string(i + 1) + " (" + quoted(lines[i]) + ")";
      lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(i));
    } else if (kind < 46) {  // duplicate a line
      const std::size_t i = below(lines.size());
      what = "duplicated line " + std::to_string(i + 1) + " (" + quoted(lines[i]) + ")";
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), lines[i]);
    } else if (kind < 54 && !key_lines.empty()) {  // a value of the wrong type
      const std::size_t i = pick(key_lines);
      const auto eq = lines[i].find('=');
      const std::string v = kWrongTypes[below(kWrongTypes.size())];
      what = "line " + std::to_string(i + 1) + ": value -> " + v;
      lines[i] = lines[i].substr(0, eq + 1) + " " + v;
    } else if (kind < 58 && !number_lines.empty()) {  // a number quoted, as a string
      const std::size_t i = pick(number_lines);
      const auto tokens = number_tokens(lines[i]);
      const Span t = tokens[below(tokens.size())];
      what = "line " + std::to_string(i + 1) + ": number quoted";
      lines[i].insert(t.end, "\"");
      lines[i].insert(t.begin, "\"");
    } else if (kind < 64 && !string_lines.empty()) {  // a misspelled choice or name
      const std::size_t i = pick(string_lines);
      const auto tokens = string_tokens(lines[i]);
      const Span t = tokens[below(tokens.size())];
      std::string s = lines[i].substr(t.begin, t.end - t.begin);
      if (s.size() >= 2 && one_in(2)) {
        const std::size_t k = below(s.size() - 1);
        std::swap(s[k], s[k + 1]);
      } else if (!s.empty() && one_in(2)) {
        s.erase(below(s.size()), 1);
      } else {
        s = one_in(2) ? s + "x" : std::string(s.empty() ? "" : s.substr(0, 1)) + "_" + s;
      }
      what = "line " + std::to_string(i + 1) + ": string -> \"" + s + "\"";
      lines[i].replace(t.begin, t.end - t.begin, s);
    } else if (kind < 70 && !key_lines.empty()) {  // a misspelled key
      const std::size_t i = pick(key_lines);
      const Span k = key_token(lines[i]);
      std::string key = lines[i].substr(k.begin, k.end - k.begin);
      if (key.size() >= 2) {
        const std::size_t p = below(key.size() - 1);
        std::swap(key[p], key[p + 1]);
      } else {
        key += "s";
      }
      what = "line " + std::to_string(i + 1) + ": key -> " + key;
      lines[i].replace(k.begin, k.end - k.begin, key);
    } else if (kind < 75) {  // an unknown key after a header (or at the top)
      const std::size_t i = header_lines.empty() || one_in(4) ? 0 : pick(header_lines) + 1;
      const std::string line = one_in(2) ? "frobnicate = 1" : "youngs_modulus = 2e7";
      what = "inserted '" + line + "' at line " + std::to_string(i + 1);
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(std::min(i, lines.size())), line);
    } else if (kind < 80) {  // truncated
      const std::size_t at = below(m.text.size() + 1);
      what = "truncated at byte " + std::to_string(at);
      m.text = m.text.substr(0, at);
      m.description += (m.description.empty() ? "" : "; ") + what;
      continue;
    } else if (kind < 86) {  // nesting absurdly deep
      constexpr std::array<std::size_t, 5> depths = {65, 300, 1000, 5000, 50000};
      const std::size_t depth = depths[below(depths.size())];
      std::string line;
      const std::size_t form = below(6);
      if (form == 0 || form == 1) {  // a dotted key, at the top or inside the table of a header
        for (std::size_t d = 0; d < depth; ++d) line += d ? ".a" : "a";
        line += " = 1";
      } else if (form == 2 || form == 3) {  // a table header, or an array-of-tables header
        for (std::size_t d = 0; d < depth; ++d) line += d ? ".a" : "a";
        line = form == 2 ? "[" + line + "]" : "[[" + line + "]]";
      } else if (form == 4) {  // inline tables with dotted keys inside
        line = "x = ";
        for (std::size_t d = 0; d < depth; ++d) line += "{a.a = ";
        line += "1" + std::string(depth, '}');
      } else {  // nested arrays
        line = "x = " + std::string(depth, '[') + std::string(depth, ']');
      }
      const std::size_t i = form == 1 && !header_lines.empty() ? pick(header_lines) + 1 : lines.size();
      what = "nesting " + std::to_string(depth) + " deep (form " + std::to_string(form) + ") at line " +
             std::to_string(i + 1);
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), line);
    } else if (kind < 92 && !key_lines.empty()) {  // an array of the wrong length, or a scalar for one
      const std::size_t i = pick(key_lines);
      const auto open = lines[i].find('[', lines[i].find('='));
      const auto close = lines[i].rfind(']');
      if (open == std::string::npos || close == std::string::npos || close < open) {
        what = "line " + std::to_string(i + 1) + ": value -> [1.0, 2.0, 3.0, 4.0]";
        lines[i] = lines[i].substr(0, lines[i].find('=') + 1) + " [1.0, 2.0, 3.0, 4.0]";
      } else if (one_in(2)) {
        what = "line " + std::to_string(i + 1) + ": array element added";
        lines[i].insert(close, ", 0.5");
      } else {
        what = "line " + std::to_string(i + 1) + ": array emptied";
        lines[i].replace(open, close - open + 1, "[]");
      }
    } else {  // a whole section removed from its header to the next one
      const std::size_t h = header_lines.empty() ? 0 : pick(header_lines);
      std::size_t e = h + 1;
      while (e < lines.size() && lines[e].find_first_not_of(" \t") != std::string::npos &&
             lines[e][lines[e].find_first_not_of(" \t")] != '[')
        ++e;
      what = "deleted lines " + std::to_string(h + 1) + "-" + std::to_string(e);
      lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(h),
                  lines.begin() + static_cast<std::ptrdiff_t>(std::min(e, lines.size())));
    }
    m.text = join_lines(lines);
    m.description += (m.description.empty() ? "" : "; ") + what;
  }
  return m;
}

}  // namespace spsph::fuzz
