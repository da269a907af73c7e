// Malformed variants of a TOML input file, for the readers' fuzz tests:
// every value replaced by every kind of wrong value (wrong types, quoted
// booleans, NaN, infinities, huge, tiny, negative and zero numbers, arrays,
// tables), sections turned into lists of tables and back, truncations and
// byte flips at fixed positions. A reader given any of them must either
// read it (where it is valid after all) or throw InputError.
#pragma once
#include <random>
#include <string>
#include <vector>

namespace flange::testing {

inline std::vector<std::string> TomlMutations(const std::string& text, unsigned seed = 1) {
  static const char* kBad[] = {"\"text\"", "\"true\"", "nan", "inf",   "-inf",   "1e308",     "-1e308", "1e-300", "-1",
                               "0",        "2.5",      "[]",  "[[1]]", "[1, 2]", "{ a = 1 }", "true",   "\"\""};
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t nl = text.find('\n', start);
    lines.push_back(text.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  auto join = [&](const std::vector<std::string>& ls) {
    std::string s;
    for (const std::string& l : ls) s += l + "\n";
    return s;
  };
  std::vector<std::string> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.empty() || l[0] == '#') continue;
    if (l[0] == '[') {
      // [x] <-> [[x]]
      std::vector<std::string> m = lines;
      m[i] = l.rfind("[[", 0) == 0 ? l.substr(1, l.size() - 2) : "[" + l + "]";
      out.push_back(join(m));
      continue;
    }
    const std::size_t eq = l.find('=');
    if (eq == std::string::npos) continue;
    for (const char* bad : kBad) {
      std::vector<std::string> m = lines;
      m[i] = l.substr(0, eq + 1) + " " + bad;
      out.push_back(join(m));
    }
    std::vector<std::string> dropped = lines;  // the key left out
    dropped.erase(dropped.begin() + static_cast<std::ptrdiff_t>(i));
    out.push_back(join(dropped));
    std::vector<std::string> doubled = lines;  // the key given twice
    doubled.insert(doubled.begin() + static_cast<std::ptrdiff_t>(i), l);
    out.push_back(join(doubled));
  }
  std::mt19937 rng(seed);
  for (int k = 0; k < 40; ++k) {
    out.push_back(text.substr(0, std::uniform_int_distribution<std::size_t>(0, text.size())(rng)));
    std::string m = text;
    for (int e = 0; e < 5; ++e)
      m[std::uniform_int_distribution<std::size_t>(0, m.size() - 1)(rng)] =
          static_cast<char>(std::uniform_int_distribution<int>(1, 255)(rng));
    out.push_back(m);
  }
  return out;
}

}  // namespace flange::testing
