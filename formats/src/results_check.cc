#include "flange/formats/results_check.h"

#include <cmath>

#include "flange/formats/h5file.h"
#include "flange/formats/results_schema.h"
#include "flange/formats/text_fields.h"

namespace flange {

ResultsCheck CheckResultsFile(const std::filesystem::path& path) {
  const h5::Reader in(path, h5::kResultsKind, h5::kResultsVersion);
  ResultsCheck r;
  if (!in.HasObject("/time")) {
    r.problems.push_back("/time: missing");
    return r;
  }
  r.samples = in.ReadDataset("/time").values.size();
  for (const char* need : {"/distance", "/speed"})
    if (!in.HasObject(need)) r.problems.push_back(std::string(need) + ": missing");
  for (const char* attr : {"status", "scenario", "solver_steps", "solver_rhs_evaluations"})
    if (!in.HasAttribute("/", attr)) r.problems.push_back(std::string("/: attribute ") + attr + " missing");
  if (in.HasAttribute("/", "complete")) r.complete = in.ReadNumberAttribute("/", "complete") != 0.0;
  std::size_t series = 0;
  for (const std::string& name : in.DatasetPaths()) {
    ++r.datasets;
    for (const char* attr : {"units", "description"}) {
      if (!in.HasAttribute(name, attr) || in.ReadStringAttribute(name, attr).empty())
        r.problems.push_back(name + ": attribute " + attr + " missing or empty");
    }
    const h5::Dataset d = in.ReadDataset(name);
    std::size_t bad = 0;
    for (double v : d.values) bad += std::isfinite(v) ? 0 : 1;
    if (bad) r.problems.push_back(name + ": " + std::to_string(bad) + " values are not finite");
    if (d.shape.size() == 1 && d.shape[0] != r.samples)
      r.problems.push_back(name + ": " + std::to_string(d.shape[0]) + " values, expected one per output time (" +
                           std::to_string(r.samples) + ")");
    series += d.shape.size() == 1 ? 1 : 0;
  }
  // the run wrote this many series (a file killed outright does not say)
  if (in.HasAttribute("/", "series_count")) {
    const double written = in.ReadNumberAttribute("/", "series_count");
    if (written != static_cast<double>(series)) {
      r.problems.push_back("/: " + std::to_string(series) + " series, but the run wrote " + FormatNumber(written) +
                           " (series were deleted or added after the run)");
    }
  }
  return r;
}

std::string FormatResultsCheck(const std::filesystem::path& path, const ResultsCheck& r) {
  std::string out;
  if (r.ok())
    return path.string() + ": ok, " + std::to_string(r.datasets) + " datasets x " + std::to_string(r.samples) +
           " output times" + (r.complete ? "" : ", incomplete: the run was interrupted") + "\n";
  for (const std::string& p : r.problems) out += path.string() + ": " + p + "\n";
  return out;
}

}  // namespace flange
