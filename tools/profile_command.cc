#include "profile_command.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "cli_common.h"
#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"
#include "flange/profiles/flange_dimensions.h"
#include "flange/profiles/import.h"
#include "flange/profiles/line_arc_spec.h"
#include "flange/profiles/rail_generator.h"
#include "flange/profiles/standard.h"
#include "flange/profiles/validate.h"

namespace flange::cli {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Summary of one profile, human and JSON. Flange dimensions come from the
// header, where every producer records them (computed here for .prf files
// written without them).
json Summarise(const ProfileData& data, const std::string& file) {
  const auto [zmin, zmax] = std::minmax_element(data.z_mm.begin(), data.z_mm.end());
  json j = {{"name", data.name},
            {"kind", ToString(data.kind)},
            {"points", data.y_mm.size()},
            {"y_range_mm", {data.y_mm.front(), data.y_mm.back()}},
            {"z_range_mm", {*zmin, *zmax}}};
  if (!file.empty()) j["file"] = file;
  if (data.meta.Has("source")) j["source"] = data.meta.Get("source");
  // what the import did to the measured rows (docs/formats.md, "Rows out of order")
  json rows = json::object();
  for (const char* key :
       {"dropped_out_of_order_points", "merged_duplicate_points", "trimmed_points", "rows_beyond_xypoints"}) {
    if (data.meta.Has(key)) rows[key] = data.meta.Get(key);
  }
  if (!rows.empty()) j["rows"] = rows;
  if (data.kind == ProfileKind::kWheel) {
    ProfileData annotated;
    const ProfileData* d = &data;
    if (!data.meta.Has("flange_sd_mm") && !data.meta.Has("flange_dimensions")) {
      annotated = data;
      AnnotateFlangeDimensions(annotated);
      d = &annotated;
    }
    if (d->meta.Has("flange_sd_mm")) {
      j["flange"] = {{"sd_mm", std::stod(d->meta.Get("flange_sd_mm"))},
                     {"sh_mm", std::stod(d->meta.Get("flange_sh_mm"))},
                     {"qr_mm", std::stod(d->meta.Get("flange_qr_mm"))}};
    } else {
      j["flange"] = {{"error", d->meta.Get("flange_dimensions")}};
    }
  }
  return j;
}

void PrintSummary(const json& j) {
  std::cout << j["name"].get<std::string>() << " (" << j["kind"].get<std::string>() << ")";
  if (j.contains("file")) std::cout << " -> " << j["file"].get<std::string>();
  std::cout << "\n  points: " << j["points"].get<std::size_t>() << "   y: " << Fmt(j["y_range_mm"][0]) << " .. "
            << Fmt(j["y_range_mm"][1]) << " mm"
            << "   z: " << Fmt(j["z_range_mm"][0]) << " .. " << Fmt(j["z_range_mm"][1]) << " mm\n";
  if (j.contains("source")) std::cout << "  source: " << j["source"].get<std::string>() << "\n";
  if (j.contains("rows")) {
    const json& r = j["rows"];
    std::string said;
    if (r.contains("dropped_out_of_order_points")) {
      said += "rows out of order dropped: " + r["dropped_out_of_order_points"].get<std::string>();
    }
    if (r.contains("merged_duplicate_points")) {
      said += std::string(said.empty() ? "" : "; ") +
              "rows repeating y merged: " + r["merged_duplicate_points"].get<std::string>();
    }
    if (r.contains("rows_beyond_xypoints")) {
      said += std::string(said.empty() ? "" : "; ") +
              "rows beyond the header's XYPoints kept: " + r["rows_beyond_xypoints"].get<std::string>();
    }
    if (!said.empty()) std::cout << "  note: " << said << "\n";
  }
  if (j.contains("flange")) {
    const json& f = j["flange"];
    if (f.contains("error")) {
      std::cout << "  flange: " << f["error"].get<std::string>() << "\n";
    } else {
      std::cout << "  flange (EN 15313): Sd " << Fmt(f["sd_mm"], 2) << " mm, Sh " << Fmt(f["sh_mm"], 2) << " mm, qR "
                << Fmt(f["qr_mm"], 2) << " mm\n";
    }
  }
}

// Output path for one result: -o for a single result, --output-dir
// otherwise (the folder is made when its parent exists, just before the
// first profile is written into it).
fs::path OutputFor(const std::string& output, const std::string& out_dir, std::size_t count, const std::string& stem) {
  if (!output.empty()) {
    if (count > 1) throw InputError("<command line>", "", "-o takes one output; use --output-dir for several");
    return output;
  }
  if (!out_dir.empty()) {
    if (!fs::is_directory(out_dir)) {
      fs::path folder = fs::absolute(out_dir);
      if (!folder.has_filename()) folder = folder.parent_path();  // "prof/"
      const fs::path parent = folder.parent_path();
      std::error_code ec;
      if (!fs::is_directory(parent) || !fs::create_directory(out_dir, ec) || ec) {
        throw InputError(out_dir, "", "cannot make the output folder (its parent folder must exist)");
      }
    }
    return fs::path(out_dir) / (stem + ".prf");
  }
  return {};
}

void Report(const std::vector<json>& rows, bool as_json) {
  if (as_json) {
    PrintJson(rows.size() == 1 ? rows[0] : json(rows));
    return;
  }
  for (const json& r : rows) PrintSummary(r);
}

}  // namespace

ProfileCommand::ProfileCommand(CLI::App& parent) {
  profile_ = parent.add_subcommand("profile", "wheel and rail profiles: standard, generated, imported");
  profile_->require_subcommand(1);

  list_ = profile_->add_subcommand("list", "list the standard profiles");
  list_->add_flag("--json", json_, "machine-readable output");

  standard_ = profile_->add_subcommand("standard", "write standard profiles from their analytic definitions");
  standard_->add_option("names", names_, "profile names (see 'flange profile list')")->required();
  standard_->add_option("-o,--output,--out", output_, "output .prf (one profile)");
  standard_->add_option("--output-dir,--out-dir", out_dir_, "output folder (several profiles)");
  standard_->add_option("--step", step_mm_, "sampling step along the curve, mm")
      ->capture_default_str()
      ->check(Within(0.001, 10.0));
  standard_->add_flag("--json", json_, "machine-readable summary");

  generate_ = profile_->add_subcommand("generate-rail", "generate a new rail head from design parameters (§1.4.1.1.4)");
  generate_->add_option("--r1", r1_, "crown radius R1, mm")->capture_default_str();
  generate_->add_option("--r2", r2_, "intermediate radius R2, mm")->capture_default_str();
  generate_->add_option("--r3", r3_, "gauge corner radius R3, mm")->capture_default_str();
  generate_->add_option("--crown-width", d_, "chord d of the R1 arc, mm")->capture_default_str();
  generate_->add_option("--flank-angle", alpha_, "flank angle alpha to the vertical, rad or 1:n")
      ->capture_default_str();
  generate_->add_option("--underside-angle", beta_, "head underside angle beta, rad or 1:n")->capture_default_str();
  generate_->add_option("--head-width", head_width_, "head width D at the end of the flank, mm")->capture_default_str();
  generate_->add_option("--head-height", head_height_, "head height H at the axis to the underside line, mm")
      ->capture_default_str();
  generate_->add_option("--name", rail_name_, "profile name")->capture_default_str();
  generate_->add_option("--step", step_mm_, "sampling step along the curve, mm")
      ->capture_default_str()
      ->check(Within(0.001, 10.0));
  generate_->add_option("-o,--output,--out", output_, "output .prf");
  generate_->add_flag("--json", json_, "machine-readable summary");

  build_ = profile_->add_subcommand("build", "build a profile from line segments and arcs (§1.4.1.1.2)");
  build_->add_option("spec", inputs_, "TOML specification (see docs/commands/profile.md)")->required();
  build_->add_option("-o,--output,--out", output_, "output .prf");
  build_->add_flag("--json", json_, "machine-readable summary");

  import_ = profile_->add_subcommand("import", "import measured profiles (MiniProf, SIMPACK, text) into .prf");
  import_->add_option("files", inputs_, "input files (.whl .ban .mpt .prw .prr .prf .txt)")
      ->required()
      ->check(CLI::ExistingFile);
  import_->add_option("-o,--output,--out", output_, "output .prf (one input)");
  import_->add_option("--output-dir,--out-dir", out_dir_, "output folder (one .prf per input profile)");
  import_->add_option("--kind", kind_, "wheel or rail (overrides the format)");
  import_->add_option("--index", index_, "profile number in .mpt files, or 'all'")->capture_default_str();
  import_->add_flag("--reflect-y", reflect_y_, "reflect y -> -y (§1.4.1.1.7)");
  import_->add_flag("--reflect-z", reflect_z_, "reflect z -> -z (§1.4.1.1.7)");
  import_->add_option("--rotate", rotate_, "rotate about x, rad or 1:n (e.g. 1:40 to remove a cant)")
      ->capture_default_str();
  import_->add_option("--move", move_, "move by Y Z mm")->expected(2);
  import_->add_flag("--no-align", no_align_, "keep the coordinates as read (no orientation check, no alignment)");
  import_->add_option("--tape-offset", tape_offset_, "MiniProf wheels: running circle distance from the inner face, mm")
      ->capture_default_str();
  import_->add_option("--thin", thin_, "thin the points to this step, mm (0 = keep all)")->capture_default_str();
  import_->add_flag("--json", json_, "machine-readable summary");

  info_ = profile_->add_subcommand("info", "summarise profiles: points, ranges, flange dimensions");
  info_->add_option("files", inputs_, "profile files (.prf or any importable format)")
      ->required()
      ->check(CLI::ExistingFile);
  info_->add_option("--kind", kind_, "wheel or rail (for formats that do not say)");
  info_->add_flag("--json", json_, "machine-readable output");
}

int ProfileCommand::Run() {
  if (list_->parsed()) return List();
  if (standard_->parsed()) return Standard();
  if (generate_->parsed()) return GenerateRail();
  if (build_->parsed()) return Build();
  if (import_->parsed()) return Import();
  if (info_->parsed()) return Info();
  return kExitBadInput;
}

int ProfileCommand::List() {
  json rows = json::array();
  for (const auto& s : StandardProfiles()) {
    rows.push_back({{"name", s.name},
                    {"aliases", s.aliases},
                    {"kind", ToString(s.kind)},
                    {"title", s.title},
                    {"source", s.source}});
  }
  if (json_) {
    PrintJson(rows);
    return kExitOk;
  }
  for (const auto& r : rows) {
    std::string name = r["name"];
    for (const auto& a : r["aliases"]) name += ", " + a.get<std::string>();
    std::printf("%-18s %-6s %s\n    %s\n", name.c_str(), r["kind"].get<std::string>().c_str(),
                r["title"].get<std::string>().c_str(), r["source"].get<std::string>().c_str());
  }
  return kExitOk;
}

int ProfileCommand::Standard() {
  if (!(step_mm_ > 0.0 && step_mm_ <= 5.0)) throw InputError("--step must be in (0, 5] mm");
  std::vector<json> rows;
  for (const std::string& n : names_) {
    const ProfileData p = MakeStandardProfile(n, step_mm_);
    const fs::path out = OutputFor(output_, out_dir_, names_.size(), p.name);
    if (!out.empty()) WriteProfileFile(out, p);
    rows.push_back(Summarise(p, out.string()));
  }
  Report(rows, json_);
  return kExitOk;
}

int ProfileCommand::GenerateRail() {
  RailParameters rp;
  rp.r1_mm = r1_;
  rp.r2_mm = r2_;
  rp.r3_mm = r3_;
  rp.d_mm = d_;
  rp.alpha = ParseAngle(alpha_, "--flank-angle");
  rp.beta = ParseAngle(beta_, "--underside-angle");
  rp.D_mm = head_width_;
  rp.H_mm = head_height_;
  std::string err;
  if (!rp.IsValid(&err)) throw InputError("<command line>", "", err);
  const RailGeometry g = SolveRail(rp);
  ProfileData p;
  p.name = rail_name_;
  p.kind = ProfileKind::kRail;
  p.meta.Set("source", "flange rail generator (§1.4.1.1.4): R1 " + Fmt(r1_, 2) + ", R2 " + Fmt(r2_, 2) + ", R3 " +
                           Fmt(r3_, 2) + ", d " + Fmt(d_, 2) + ", alpha " + Fmt(rp.alpha, 5) + " rad, beta " +
                           Fmt(rp.beta, 5) + " rad, D " + Fmt(head_width_, 2) + ", H " + Fmt(head_height_, 2) + " mm");
  p.meta.Set("frame", kRailFrame);
  p.meta.Set("generator_alpha2_rad", Fmt(g.alpha2, 6));
  p.meta.Set("generator_h_mm", Fmt(g.h_mm, 4));
  BuildRail(rp).Sample(step_mm_, p.y_mm, p.z_mm);
  const fs::path out = OutputFor(output_, "", 1, p.name);
  if (!out.empty()) WriteProfileFile(out, p);
  json j = Summarise(p, out.string());
  j["alpha2_rad"] = g.alpha2;
  j["flank_height_mm"] = g.h_mm;
  j["points_ABCD_mm"] = {{g.yA, g.zA}, {g.yB, g.zB}, {g.yC, g.zC}, {g.yD, g.zD}};
  if (json_) {
    PrintJson(j);
  } else {
    PrintSummary(j);
    std::cout << "  solved: alpha2 " << Fmt(g.alpha2, 5) << " rad, flank height h " << Fmt(g.h_mm, 3) << " mm; A ("
              << Fmt(g.yA) << ", " << Fmt(g.zA) << ") B (" << Fmt(g.yB) << ", " << Fmt(g.zB) << ") C (" << Fmt(g.yC)
              << ", " << Fmt(g.zC) << ") D (" << Fmt(g.yD) << ", " << Fmt(g.zD) << ") mm\n";
  }
  return kExitOk;
}

int ProfileCommand::Build() {
  const ProfileData p = BuildProfileFromSpec(inputs_.front());
  const fs::path out = OutputFor(output_, "", 1, p.name);
  if (!out.empty()) WriteProfileFile(out, p);
  Report({Summarise(p, out.string())}, json_);
  return kExitOk;
}

int ProfileCommand::Import() {
  ImportOptions o;
  if (!kind_.empty()) o.kind = ParseProfileKind(kind_, "--kind");
  o.reflect_y = reflect_y_;
  o.reflect_z = reflect_z_;
  o.rotate_rad = ParseAngle(rotate_, "--rotate");
  if (!move_.empty()) {
    o.move_y_mm = move_[0];
    o.move_z_mm = move_[1];
  }
  o.align = !no_align_;
  o.wheel_tape_offset_mm = tape_offset_;
  if (thin_ < 0.0) throw InputError("--thin must be >= 0 mm");
  o.thin_step_mm = thin_;
  // expand inputs x profile indices
  struct Job {
    std::string file;
    int index;
    int count;  // profiles in the file
  };
  std::optional<double> index;
  if (index_ != "all") {
    index = ParseNumber(index_);
    if (!index || *index < 1 || *index != static_cast<int>(*index)) {
      throw InputError("--index must be a number >= 1 or 'all'");
    }
  }
  std::vector<Job> jobs;
  for (const std::string& f : inputs_) {
    const int n = CountProfiles(f);
    if (!index) {
      for (int i = 1; i <= n; ++i) jobs.push_back({f, i, n});
    } else {
      jobs.push_back({f, static_cast<int>(*index), n});
    }
  }
  std::vector<json> rows;
  std::size_t done = 0;
  for (const Job& job : jobs) {
    o.index = job.index;
    ProfileData p = ImportProfile(job.file, o);
    std::string stem = fs::path(job.file).stem().string();
    if (job.count > 1) stem += "-" + std::to_string(job.index);
    const fs::path out = OutputFor(output_, out_dir_, jobs.size(), stem);
    if (!out.empty()) WriteProfileFile(out, p);
    rows.push_back(Summarise(p, out.string()));
    if (jobs.size() > 10 && !json_) {
      std::cerr << "\rimported " << ++done << " / " << jobs.size() << std::flush;
    }
  }
  if (jobs.size() > 10 && !json_) std::cerr << "\n";
  Report(rows, json_);
  return kExitOk;
}

int ProfileCommand::Info() {
  std::vector<json> rows;
  ImportOptions o;
  if (!kind_.empty()) o.kind = ParseProfileKind(kind_, "--kind");
  for (const std::string& f : inputs_) {
    const bool prf = fs::path(f).extension() == ".prf";
    ProfileData p = prf ? ReadProfileFile(f) : ImportProfile(f, o);
    if (prf) ValidateProfilePoints(p.y_mm, p.z_mm, f);  // imports validate already
    json j = Summarise(p, "");
    j["file"] = f;
    rows.push_back(j);
  }
  Report(rows, json_);
  return kExitOk;
}

}  // namespace flange::cli
