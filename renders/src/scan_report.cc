// `flange report` of a scan folder (report.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "figure_common.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/scan_summary_file.h"
#include "flange/renders/figures.h"
#include "flange/renders/report.h"
#include "part_folder.h"

namespace flange::renders {
namespace {

constexpr std::size_t kTableRows = 1000;  // summary rows shown (summary.csv has every case)

std::string Number(double v) {
  if (std::isnan(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::string CaseName(int id) {
  char b[32];
  std::snprintf(b, sizeof b, "case_%04d", id);
  return b;
}

struct Worst {
  const ScanSummaryQuantity* q;
  std::size_t row;
};

}  // namespace

std::string WriteScanReport(const std::string& scan, const std::string& folder) {
  std::filesystem::path root(scan);
  if (!std::filesystem::is_directory(root)) root = root.parent_path();
  const std::filesystem::path summary = root / "summary.h5";
  const ScanSummaryData d = ReadScanSummaryFile(summary);
  const std::filesystem::path target(folder);
  CheckReportTarget(target);
  PartFolder part(target);
  const std::filesystem::path& dir = part.dir();
  const std::size_t n = d.cases.size();
  int ok = 0;
  for (const int k : d.ok) ok += k;
  // the quantities' worst cases (finite values only)
  std::vector<Worst> worst;
  for (const ScanSummaryQuantity& q : d.quantities) {
    std::size_t best = n;
    for (std::size_t r = 0; r < n; ++r) {
      if (!std::isfinite(q.values[r])) continue;
      if (best == n || (q.smallest_worst ? q.values[r] < q.values[best] : q.values[r] > q.values[best])) best = r;
    }
    if (best < n) worst.push_back({&q, best});
  }
  // a run report per distinct worst case
  std::map<int, std::string> reports;  // case -> link, or why there is none
  for (const Worst& w : worst) {
    const int id = d.cases[w.row];
    if (reports.count(id)) continue;
    try {
      if (d.results[w.row].empty()) throw InputError(d.status[w.row]);
      WriteReport((root / d.results[w.row]).string(), (dir / CaseName(id)).string(), "");
      reports[id] = CaseName(id) + "/index.html";
    } catch (const std::exception& e) {
      reports[id] = std::string("!") + e.what();
    }
  }
  // each quantity against the first numeric parameter
  std::vector<std::pair<std::string, std::string>> figures;
  const auto numeric =
      std::find_if(d.parameters.begin(), d.parameters.end(), [](const ScanSummaryParameter& p) { return p.numeric; });
  if (numeric != d.parameters.end())
    for (const ScanSummaryQuantity& q : d.quantities) {
      if (std::none_of(q.values.begin(), q.values.end(), [](double v) { return std::isfinite(v); })) continue;
      FigureJob j;
      j.file = summary.string();
      j.out = (dir / ("scan_" + q.name + ".png")).string();
      j.vars = {q.name};
      j.x = numeric->key;
      j.height = 600;
      ScanFigure(j);
      figures.emplace_back("scan_" + q.name + ".png", Axis(q.name, q.units) + " against " + numeric->key);
    }
  auto params = [&](std::size_t r) {
    std::string s;
    for (const ScanSummaryParameter& p : d.parameters) s += (s.empty() ? "" : ", ") + p.key + " = " + p.text[r];
    return s;
  };
  const std::string title = "Scan report: " + std::filesystem::absolute(root).lexically_normal().filename().string();
  const std::vector<std::string> facts = {
      std::to_string(n) + " cases, " + std::to_string(ok) + " completed or settled, " + std::to_string(n - ok) + " not",
      "base scenario: " + d.scenario, "summary: " + summary.string() + " (and summary.csv)"};
  std::string md = "# " + title + "\n\n", html;
  const auto esc = HtmlEscape;
  html = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + esc(title) +
         "</title>\n<style>body{font-family:sans-serif;max-width:1250px;margin:auto}table{border-collapse:collapse}"
         "td,th{border:1px solid #999;padding:3px 8px}img{max-width:100%}</style></head><body>\n<h1>" +
         esc(title) + "</h1>\n<ul>\n";
  for (const std::string& f : facts) {
    md += "- " + f + "\n";
    html += "<li>" + esc(f) + "</li>\n";
  }
  html += "</ul>\n";
  // worst cases
  md +=
      "\n## Worst case of each quantity\n\n| quantity | worst | case | parameters | status | report |\n"
      "|---|---|---|---|---|---|\n";
  html +=
      "<h2>Worst case of each quantity</h2>\n<table>\n<tr><th>quantity</th><th>worst</th><th>case</th>"
      "<th>parameters</th><th>status</th><th>report</th></tr>\n";
  for (const Worst& w : worst) {
    const int id = d.cases[w.row];
    const std::string& link = reports[id];
    const bool has = !link.empty() && link[0] != '!';
    const std::string what = Axis(w.q->name, w.q->units) + (w.q->smallest_worst ? ", smallest" : ", largest");
    md += "| " + what + " | " + Number(w.q->values[w.row]) + " | " + std::to_string(id) + " | " + params(w.row) +
          " | " + d.status[w.row] + " | " +
          (has ? "[" + CaseName(id) + "](" + CaseName(id) + "/index.md)" : "none: " + link.substr(1)) + " |\n";
    html += "<tr><td>" + esc(what) + "</td><td>" + Number(w.q->values[w.row]) + "</td><td>" + std::to_string(id) +
            "</td><td>" + esc(params(w.row)) + "</td><td>" + esc(d.status[w.row]) + "</td><td>" +
            (has ? "<a href=\"" + link + "\">" + CaseName(id) + "</a>" : "none: " + esc(link.substr(1))) +
            "</td></tr>\n";
  }
  html += "</table>\n";
  // the summary
  md += "\n## Cases\n\n| case |";
  html += "<h2>Cases</h2>\n<table>\n<tr><th>case</th>";
  for (const ScanSummaryParameter& p : d.parameters) {
    md += " " + p.key + " |";
    html += "<th>" + esc(p.key) + "</th>";
  }
  md += " status |";
  html += "<th>status</th>";
  for (const ScanSummaryQuantity& q : d.quantities) {
    md += " " + Axis(q.name, q.units) + " |";
    html += "<th>" + esc(Axis(q.name, q.units)) + "</th>";
  }
  md += "\n|---|";
  for (std::size_t k = 0; k < d.parameters.size() + d.quantities.size() + 1; ++k) md += "---|";
  md += "\n";
  html += "</tr>\n";
  for (std::size_t r = 0; r < std::min(n, kTableRows); ++r) {
    md += "| " + std::to_string(d.cases[r]) + " |";
    html += "<tr><td>" + std::to_string(d.cases[r]) + "</td>";
    for (const ScanSummaryParameter& p : d.parameters) {
      md += " " + p.text[r] + " |";
      html += "<td>" + esc(p.text[r]) + "</td>";
    }
    md += " " + d.status[r] + " |";
    html += "<td>" + esc(d.status[r]) + "</td>";
    for (const ScanSummaryQuantity& q : d.quantities) {
      md += " " + Number(q.values[r]) + " |";
      html += "<td>" + Number(q.values[r]) + "</td>";
    }
    md += "\n";
    html += "</tr>\n";
  }
  html += "</table>\n";
  if (n > kTableRows) {
    const std::string more =
        "The first " + std::to_string(kTableRows) + " of " + std::to_string(n) + " cases; summary.csv has them all.";
    md += "\n" + more + "\n";
    html += "<p>" + esc(more) + "</p>\n";
  }
  md += "\n## Figures\n\n";
  html += "<h2>Figures</h2>\n";
  for (const auto& [name, caption] : figures) {
    md += "### " + caption + "\n\n![" + caption + "](" + name + ")\n\n";
    html += "<h3>" + esc(caption) + "</h3>\n<img src=\"" + name + "\" alt=\"" + esc(caption) + "\">\n";
  }
  html += "</body></html>\n";
  WriteTextAtomically(dir / "index.md", md);
  WriteTextAtomically(dir / "index.html", html);
  part.Commit(target);
  return Line("%s: scan report of %zu cases with %zu figures and %zu case reports -> %s (and index.html)", root.c_str(),
              n, figures.size(), reports.size(), (target / "index.md").c_str()) +
         part.note();
}

}  // namespace flange::renders
