#include "flange/scans/scan_cases.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "flange/formats/error.h"

namespace flange::scans {
namespace {

// The contents of a file an option names (relative to the scan file's
// folder), so that an edited profile gives a new key; "" for other values.
std::string FileContents(const std::filesystem::path& folder, const std::string& value) {
  std::error_code ec;
  const std::filesystem::path p =
      std::filesystem::path(value).is_absolute() ? std::filesystem::path(value) : folder / value;
  if (value.empty() || !std::filesystem::is_regular_file(p, ec)) return "";
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string QuantityText(const Quantity& q) {
  std::ostringstream os;
  os.precision(17);
  os << q.name << '|' << static_cast<int>(q.kind) << '|' << q.variable << '|' << q.functional.name << '|' << q.smallest
     << '|' << q.from << '|' << q.to << '|' << q.lowpass << '|' << q.sliding << '|' << q.comfort << '|' << q.sensor
     << '|' << q.run << '\n';
  return os.str();
}

}  // namespace

std::string HashHex(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::vector<ScanCase> ExpandCases(const ScanDefinition& d) {
  const std::filesystem::path folder = d.file.parent_path();
  // the factors: parameters of their own, with their zipped companions
  std::vector<std::size_t> factor_of(d.parameters.size());
  std::vector<std::size_t> factors;  // parameter index of each factor
  for (std::size_t i = 0; i < d.parameters.size(); ++i) {
    if (d.parameters[i].zip.empty()) {
      factor_of[i] = factors.size();
      factors.push_back(i);
      continue;
    }
    for (std::size_t j = 0; j < i; ++j)
      if (d.parameters[j].key == d.parameters[i].zip) factor_of[i] = factor_of[j];
  }
  double total = 1.0;
  for (const std::size_t f : factors) total *= static_cast<double>(d.parameters[f].values.size());
  if (total > static_cast<double>(kMaxCases))
    throw InputError(d.file.string(), "",
                     "the parameters give " + std::to_string(static_cast<long long>(total)) + " cases (at most " +
                         std::to_string(kMaxCases) + "; a range's step too small?)");
  const std::string scenario_text = FileContents(d.scenario.parent_path(), d.scenario.string());
  std::string quantities;
  for (const Quantity& q : d.quantities) quantities += QuantityText(q);
  std::vector<ScanCase> cases;
  std::vector<std::size_t> odometer(factors.size(), 0);
  for (std::size_t n = 0; n < static_cast<std::size_t>(total); ++n) {
    ScanCase c;
    c.id = static_cast<int>(n) + 1;
    c.sets = d.sets;
    std::vector<Prepare> prepare = d.prepare;
    for (std::size_t i = 0; i < d.parameters.size(); ++i) {
      const Parameter& p = d.parameters[i];
      const std::size_t level = odometer[factor_of[i]];
      c.level.push_back(level);
      const Value& v = p.values[level];
      if (p.key.rfind("prepare.", 0) != 0) {
        c.sets.push_back(p.key + "=" + v.text);
        continue;
      }
      const std::string rest = p.key.substr(8);
      const std::string section = rest.substr(0, rest.find('.')), option = rest.substr(rest.find('.') + 1);
      for (Prepare& q : prepare) {
        if (q.name != section) continue;
        auto it = std::find_if(q.options.begin(), q.options.end(), [&](const auto& o) { return o.first == option; });
        if (it == q.options.end()) q.options.emplace_back(option, v);
        else it->second = v;
      }
    }
    std::string key_text = scenario_text + '\0' + quantities;
    for (const std::string& s : c.sets) key_text += s + '\0';
    for (const Prepare& q : prepare) {
      PreparedInput in;
      in.command = q.command;
      in.sets = q.sets;
      std::string text = q.command + '\0';
      for (const auto& [option, v] : q.options) {
        if (v.flag) {
          if (v.text == "true") in.args.push_back("--" + option);
        } else {
          in.args.push_back("--" + option);
          in.args.push_back(v.text);
        }
        text += option + '=' + v.text + '\0' + FileContents(folder, v.text) + '\0';
      }
      in.key = HashHex(text);
      in.file_name = q.command + "_" + in.key + ".h5";
      key_text += in.key + '\0';
      c.prepared.push_back(in);
    }
    c.key = HashHex(key_text);
    cases.push_back(c);
    for (std::size_t f = factors.size(); f-- > 0;) {
      if (++odometer[f] < d.parameters[factors[f]].values.size()) break;
      odometer[f] = 0;
    }
  }
  return cases;
}

}  // namespace flange::scans
