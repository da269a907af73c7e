#include "flange/runtime/track/rail_tables.h"

#include <algorithm>
#include <cmath>

#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"
#include "flange/formats/toml_input.h"

namespace flange::runtime {

RailTables RailTables::Read(const std::filesystem::path& file, double jump_limit_m) {
  RailTables r;
  const toml_input::Document doc = toml_input::Document::Read(file);
  toml_input::Table root = doc.Root();
  const char* const names[2] = {"left", "right"};
  for (std::size_t side = 0; side < 2; ++side) {
    for (toml_input::Table& t : root.Sections(names[side])) {
      Station st;
      st.s = t.Number("s");
      const std::filesystem::path name = t.String("table");
      const std::filesystem::path p = name.is_relative() ? file.parent_path() / name : name;
      if (!std::filesystem::exists(p)) t.Fail("table", t.Name("table") + ": no such file: " + p.string());
      const auto known = std::find(r.paths_.begin(), r.paths_.end(), p);
      if (known == r.paths_.end()) {
        r.tables_.push_back(std::make_shared<const ContactTable>(ContactTable::Load(p, jump_limit_m)));
        r.paths_.push_back(p);
      }
      st.table = static_cast<std::size_t>(std::find(r.paths_.begin(), r.paths_.end(), p) - r.paths_.begin());
      if (!r.side_[side].empty() && !(st.s > r.side_[side].back().s))
        t.Fail("s", t.Name("s") + ": the stations of a rail must follow each other along the track (s increasing)");
      t.Done();
      r.side_[side].push_back(st);
    }
    if (r.side_[side].empty())
      throw InputError(file.string(), "", std::string("no [[") + names[side] + "]] station: every rail needs one");
  }
  root.Done();
  return r;
}

RailTables::Here RailTables::At(int side, double s) const {
  const std::vector<Station>& st = side_[static_cast<std::size_t>(side)];
  const auto after = std::upper_bound(st.begin(), st.end(), s, [](double v, const Station& a) { return v < a.s; });
  if (after == st.begin()) return {tables_[st.front().table].get(), nullptr, 0.0};
  if (after == st.end()) return {tables_[st.back().table].get(), nullptr, 0.0};
  const Station& a = *(after - 1);
  const Station& b = *after;
  return {tables_[a.table].get(), tables_[b.table].get(), (s - a.s) / (b.s - a.s)};
}

std::string RailTables::Mismatch(const ContactTable& table) const {
  const ContactTableData& d = table.data();
  for (std::size_t i = 0; i < tables_.size(); ++i) {
    const ContactTableData& t = tables_[i]->data();
    const std::string which = "rail table " + paths_[i].string();
    for (std::size_t side = 0; side < 2; ++side) {
      if (ToLower(t.side[side].wheel.name) != ToLower(d.side[side].wheel.name))
        return which + " has the wheel '" + t.side[side].wheel.name + "' but the run's table '" +
               d.side[side].wheel.name + "'";
      if (std::abs(t.side[side].inclination_rad - d.side[side].inclination_rad) > 1e-9)
        return which + " has another rail inclination than the run's table";
    }
    if (std::abs(t.r0_m - d.r0_m) > 1e-9 || std::abs(t.running_circles_m - d.running_circles_m) > 1e-9)
      return which + " has r0 " + FormatNumber(t.r0_m) + " m and running circles " + FormatNumber(t.running_circles_m) +
             " m apart, the run's table " + FormatNumber(d.r0_m) + " and " + FormatNumber(d.running_circles_m) + " m";
  }
  return "";
}

}  // namespace flange::runtime
