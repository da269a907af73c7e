#include "flange/scans/case_record.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace flange::scans {

std::string RecordLine(const CaseRecord& r) {
  nlohmann::json j = {{"case", r.id},     {"key", r.key},         {"status", r.status},
                      {"ok", r.ok},       {"values", r.values},   {"units", r.units},
                      {"notes", r.notes}, {"results", r.results}, {"wall", r.wall}};
  return j.dump();  // NaN becomes null; doubles round-trip
}

std::optional<CaseRecord> ParseRecordLine(const std::string& line) {
  const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  try {
    CaseRecord r;
    r.id = j.at("case").get<int>();
    r.key = j.at("key").get<std::string>();
    r.status = j.at("status").get<std::string>();
    r.ok = j.at("ok").get<bool>();
    for (const nlohmann::json& v : j.at("values"))
      r.values.push_back(v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>());
    r.units = j.at("units").get<std::vector<std::string>>();
    r.notes = j.at("notes").get<std::string>();
    r.results = j.at("results").get<std::string>();
    r.wall = j.at("wall").get<double>();
    if (r.units.size() != r.values.size()) return std::nullopt;
    return r;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

std::map<int, CaseRecord> Journal::Read() const {
  std::map<int, CaseRecord> out;
  std::ifstream in(file_);
  std::string line;
  while (std::getline(in, line))
    if (const std::optional<CaseRecord> r = ParseRecordLine(line)) out[r->id] = *r;
  return out;
}

void Journal::Repair() const {
  std::ifstream in(file_, std::ios::binary | std::ios::ate);
  if (!in || in.tellg() <= 0) return;
  in.seekg(-1, std::ios::end);
  char last = '\n';
  in.get(last);
  in.close();
  if (last == '\n') return;
  std::ofstream out(file_, std::ios::binary | std::ios::app);
  out << '\n';
}

void Journal::Append(const CaseRecord& r) const {
  const std::string line = RecordLine(r) + "\n";
  const int fd = open(file_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) throw std::runtime_error("cannot open the journal " + file_.string() + ": " + std::strerror(errno));
  const char* p = line.data();
  std::size_t left = line.size();
  while (left > 0) {
    const ssize_t n = write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      close(fd);
      throw std::runtime_error("cannot write the journal " + file_.string() + ": " + std::strerror(errno));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  fsync(fd);
  close(fd);
}

}  // namespace flange::scans
