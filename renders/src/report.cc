#include "flange/renders/report.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "figure_common.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/results_schema.h"
#include "flange/formats/text_fields.h"
#include "flange/renders/figures.h"
#include "part_folder.h"
#include "report_tables.h"

namespace flange::renders {

std::string WriteReport(const std::string& file, const std::string& folder, const std::string& table) {
  const h5::Reader in(file, h5::kResultsKind, h5::kResultsVersion);
  // built beside the folder and renamed into place at the end, so that a
  // report that fails leaves nothing behind
  const std::filesystem::path target(folder);
  CheckReportTarget(target);
  PartFolder part(target);
  const std::filesystem::path& dir = part.dir();
  FigureJob plot;
  plot.file = file;
  plot.table = table;
  plot.vs = "distance";
  std::vector<std::pair<std::string, std::string>> figures;  // file, caption
  // a file that keeps only a selection of series (run's [output]) may lack
  // what a figure needs: that figure is left out with a note
  std::string skipped;
  auto draw = [&](const std::string& name, const std::string& caption, std::string (*f)(const FigureJob&)) {
    plot.out = (dir / name).string();
    plot.title.clear();
    try {
      (void)f(plot);
    } catch (const NotRecordedError& e) {
      skipped += "\n- " + caption + ": " + e.what();
      return;
    }
    figures.emplace_back(name, caption);
  };
  // the largest values and where they are
  struct Peak {
    double value = -1.0, time = 0.0;
    std::string where;
  };
  Peak q, y, lv, weinstock;
  Peak safety{1e300, 0.0, ""};
  const std::vector<double> t = in.ReadDataset("/time").values;
  auto scan = [&](const std::string& name, const std::string& where, Peak* p, bool smallest = false) {
    if (!in.HasObject(name)) return;
    const std::vector<double> v = in.ReadDataset(name).values;
    for (std::size_t i = 0; i < v.size() && i < t.size(); ++i) {
      const double a = smallest ? v[i] : std::abs(v[i]);
      if (smallest ? a < p->value : a > p->value) *p = {a, t[i], where};
    }
  };
  int wheelsets = 0;
  while (in.HasObject(h5::WheelGroup(wheelsets + 1, 0) + "Q")) ++wheelsets;
  if (wheelsets == 0) throw InputError(file, "/wheelset1/left/Q", "no wheel forces in the results");
  for (int k = 1; k <= wheelsets; ++k) {
    const std::string ws = h5::WheelsetGroup(k);
    for (const char* side : {"left", "right"}) {
      const std::string where = "wheelset " + std::to_string(k) + " " + side;
      scan(ws + "/" + side + "/Q", where, &q);
      scan(ws + "/" + side + "/Y", where, &y);
      scan(ws + "/" + side + "/L_over_V", where, &lv);
      scan(ws + "/" + side + "/safety_factor", where, &safety, true);
    }
    scan(ws + "/weinstock", "wheelset " + std::to_string(k), &weinstock);
    plot.vars = {ws.substr(1) + "/left/Q", ws.substr(1) + "/right/Q", ws.substr(1) + "/left/Y",
                 ws.substr(1) + "/right/Y"};
    draw("wheel_forces_" + std::to_string(k) + ".png", "wheel forces Q and Y of wheelset " + std::to_string(k),
         ResultsFigure);
    plot.wheelset = k;
    if (in.HasObject(ws + "/weinstock"))
      draw("derailment_" + std::to_string(k) + ".png",
           "derailment criteria of wheelset " + std::to_string(k) + " with their limits", DerailmentFigure);
    if (in.HasAttribute("/", "flange_clearance_left_m") && in.HasObject("/bodies/wheelset_" + std::to_string(k) + "/y"))
      draw("gangway_" + std::to_string(k) + ".png", "wheelset " + std::to_string(k) + " in its flangeway",
           GangwayFigure);
  }
  if (in.HasObject("/bodies/car_body/y_acceleration")) {
    plot.vars = {"bodies/car_body/y_acceleration", "bodies/car_body/z_acceleration"};
    draw("car_body_accelerations.png", "car body accelerations at its centre of gravity (track frame)", ResultsFigure);
  }
  // a driven or braked run (a locomotive's): its speed with the tractive
  // effort and braking force, and each wheel's adhesion use
  const bool traction = in.HasObject("/traction/tractive_effort"), brakes = in.HasObject("/brakes/braking_force");
  if (traction || brakes) {
    // against time: the frame's distance says little when the vehicle's
    // own speed departs from it
    plot.vs = "time";
    plot.vars = {"speed"};
    if (traction) plot.vars.push_back("traction/tractive_effort");
    if (brakes) plot.vars.push_back("brakes/braking_force");
    draw("traction_and_brakes.png",
         std::string("speed") + (traction ? ", tractive effort" : "") + (brakes ? ", braking force" : ""),
         ResultsFigure);
    plot.vars.clear();
    for (int k = 1; k <= wheelsets; ++k)
      for (const char* side : {"left", "right"})
        if (const std::string a = h5::WheelsetGroup(k) + "/" + side + "/adhesion_use"; in.HasObject(a))
          plot.vars.push_back(a.substr(1));
    if (!plot.vars.empty()) draw("adhesion_use.png", "each wheel's adhesion use, |(Fx, Fy)| / (mu N)", ResultsFigure);
    plot.vs = "distance";
  }
  // a shaker rig's run: the rails' motion under the first wheelset and the
  // bodies' bounce it drives, against time
  if (in.HasAttribute("/", "rails_moved_in_time") && in.ReadNumberAttribute("/", "rails_moved_in_time") == 1.0) {
    plot.vars = {"wheelset1/left/irregularity_vertical", "wheelset1/right/irregularity_vertical"};
    for (const char* b : {"bodies/car_body/z", "bodies/front_bogie/z", "bodies/wheelset_1/z"})
      if (in.HasObject(std::string("/") + b)) plot.vars.push_back(b);
    plot.vs = "time";
    draw("shaker_rig.png", "shaker rig: the rails moved under wheelset 1 and the bodies' vertical motion",
         ResultsFigure);
    plot.vs = "distance";
  }
  // a roller rig's run: each roller's drive torque against time
  plot.vars.clear();
  for (int k = 1; k <= wheelsets; ++k)
    for (const char* side : {"left", "right"})
      if (const std::string r = h5::WheelsetGroup(k) + "/" + side + "/roller_torque"; in.HasObject(r))
        plot.vars.push_back(r.substr(1));
  if (!plot.vars.empty()) {
    plot.vs = "time";
    draw("roller_torques.png", "roller rig: each roller's drive torque holding its speed (about +y)", ResultsFigure);
    plot.vs = "distance";
  }
  // a train's couplings: each one's tension and stroke against time; a
  // drive's gear and rack meshes: each one's force
  std::vector<std::string> tensions, strokes, meshes;
  for (const std::string& p : in.DatasetPaths()) {
    if (p.rfind("/elements/", 0) != 0) continue;
    const std::string g = p.substr(0, p.rfind('/'));
    const std::string kind = in.HasAttribute(g, "kind") ? in.ReadStringAttribute(g, "kind") : "";
    if (kind == "coupling" && p.ends_with("/tension")) {
      tensions.push_back(p.substr(1));
      strokes.push_back(g.substr(1) + "/stroke");
    }
    if ((kind == "gear" || kind == "rack") && p.ends_with("/mesh_force")) meshes.push_back(p.substr(1));
  }
  if (!meshes.empty()) {
    plot.vs = "time";
    plot.vars = meshes;
    draw("meshes.png", "gear and rack meshes: force along the line of action (> 0 pressing the pinion's teeth back)",
         ResultsFigure);
    plot.vs = "distance";
  }
  if (!tensions.empty()) {
    plot.vs = "time";
    plot.vars = tensions;
    draw("couplings_tension.png", "the train's couplings: tension (> 0 the draw gear pulls, < 0 the buffers push)",
         ResultsFigure);
    plot.vars = strokes;
    draw("couplings_stroke.png", "the train's couplings: stroke (> 0 apart)", ResultsFigure);
    plot.vs = "distance";
  }
  // the contact window where Y/Q is largest (needs the run's contact table)
  std::string contact_note;
  if (lv.value > 0.0) {
    const std::size_t sp = lv.where.rfind(' ');
    plot.wheel = lv.where.substr(std::string("wheelset ").size(), sp - std::string("wheelset ").size()) +
                 (lv.where.substr(sp + 1) == "left" ? "L" : "R");
    plot.time = lv.time;
    try {
      draw("contact_max_y_over_q.png",
           "contact at the largest Y/Q (" + lv.where + ", t = " + FormatNumber(lv.time) + " s)", ContactFigure);
      draw("patch_max_y_over_q.png", "contact patch there: adhesion and slip (FASTSIM)", PatchFigure);
    } catch (const InputError& e) {
      contact_note = std::string("\nNo contact window: ") + e.what() + "\n";
    }
  }
  // the index: the same facts as Markdown and as HTML
  auto num = [&](const char* a) { return in.HasAttribute("/", a) ? in.ReadNumberAttribute("/", a) : 0.0; };
  auto fmt = [](const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return std::string(b);
  };
  const std::string title = "Run report: " + std::filesystem::path(file).filename().string();
  const std::vector<std::string> facts = {
      "status: " + in.ReadStringAttribute("/", "status"),
      "vehicle: " + in.ReadStringAttribute("/", in.HasAttribute("/", "vehicle_name") ? "vehicle_name" : "vehicle") +
          ", track: " + (in.HasAttribute("/", "track") ? in.ReadStringAttribute("/", "track") : std::string("tangent")),
      "simulated " + fmt("%.3f", t.empty() ? 0.0 : t.back()) + " s in " + fmt("%.3f", num("wall_time_s")) +
          " s wall; " + fmt("%.0f", num("solver_steps")) + " steps, " + fmt("%.0f", num("solver_rhs_evaluations")) +
          " right-hand sides, " + fmt("%.0f", num("solver_jacobian_evaluations")) + " Jacobians"};
  struct Row {
    std::string quantity, value;
    const Peak* peak;
  };
  const std::vector<Row> rows = {{"Q (kN)", fmt("%.1f", 1e-3 * q.value), &q},
                                 {"Y (kN)", fmt("%.1f", 1e-3 * y.value), &y},
                                 {"Y/Q", fmt("%.3f", lv.value), &lv},
                                 {"Weinstock", fmt("%.3f", std::max(weinstock.value, 0.0)), &weinstock},
                                 {"smallest safety factor S_RU", fmt("%.2f", safety.value), &safety}};
  const std::string limits = "Nadal limit q0: " + fmt("%.3f", num("nadal_limit_left")) + " left, " +
                             fmt("%.3f", num("nadal_limit_right")) + " right.";
  std::string md = "# " + title + "\n\n";
  for (const std::string& f : facts) md += "- " + f + "\n";
  md += "\n| quantity | largest | where | t (s) |\n|---|---|---|---|\n";
  for (const Row& r : rows)
    md += "| " + r.quantity + " | " + r.value + " | " + r.peak->where + " | " + fmt("%.3f", r.peak->time) + " |\n";
  const ReportTables tables = AssessmentTables(file);
  if (!skipped.empty()) skipped = "\nFigures left out (the file keeps only a selection of series):\n" + skipped + "\n";
  md += "\n" + limits + "\n" + contact_note + skipped + tables.markdown + "\n## Figures\n\n";
  for (const auto& [name, caption] : figures) md += "### " + caption + "\n\n![" + caption + "](" + name + ")\n\n";
  WriteTextAtomically(dir / "index.md", md);
  // HTML for a browser with the figures inline
  const auto esc = HtmlEscape;
  std::string html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + esc(title) +
      "</title>\n<style>body{font-family:sans-serif;max-width:1250px;margin:auto}table{border-collapse:collapse}"
      "td,th{border:1px solid #999;padding:3px 8px}img{max-width:100%}</style></head><body>\n<h1>" +
      esc(title) + "</h1>\n<ul>\n";
  for (const std::string& f : facts) html += "<li>" + esc(f) + "</li>\n";
  html += "</ul>\n<table>\n<tr><th>quantity</th><th>largest</th><th>where</th><th>t (s)</th></tr>\n";
  for (const Row& r : rows)
    html += "<tr><td>" + esc(r.quantity) + "</td><td>" + r.value + "</td><td>" + esc(r.peak->where) + "</td><td>" +
            fmt("%.3f", r.peak->time) + "</td></tr>\n";
  html += "</table>\n<p>" + esc(limits) + "</p>\n";
  if (!contact_note.empty()) html += "<p>" + esc(contact_note) + "</p>\n";
  if (!skipped.empty()) html += "<pre>" + esc(skipped) + "</pre>\n";
  html += tables.html + "<h2>Figures</h2>\n";
  for (const auto& [name, caption] : figures)
    html += "<h3>" + esc(caption) + "</h3>\n<img src=\"" + name + "\" alt=\"" + esc(caption) + "\">\n";
  html += "</body></html>\n";
  WriteTextAtomically(dir / "index.html", html);
  part.Commit(target);
  return Line("%s: report with %zu figures -> %s (and index.html)", file.c_str(), figures.size(),
              (target / "index.md").c_str()) +
         part.note();
}

}  // namespace flange::renders
