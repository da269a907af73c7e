// A report folder being written beside its target: removed unless
// committed, then renamed over the target (a previous report there is
// replaced). Internal to renders (report.cc, scan_report.cc).
#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"

namespace flange::renders {

class PartFolder {
 public:
  // Builds in `<target>.part-<pid>`. Folders `<target>.part-<pid>` of a report
  // killed outright (its process gone) are removed first, and note() says so.
  explicit PartFolder(const std::filesystem::path& target) : dir_(target) {
    dir_ += ".part-" + std::to_string(::getpid());
    std::error_code ec;
    for (const LeftoverPart& p : LeftoverParts(target)) {
      std::size_t files = 0;
      for (const auto& e : std::filesystem::directory_iterator(p.path, ec)) files += e.is_regular_file() ? 1 : 0;
      std::filesystem::remove_all(p.path, ec);
      note_ += "\nnote: removed " + p.path.string() + ", left by a report killed outright (process " +
               std::to_string(p.pid) + " is gone; " + std::to_string(files) + " files, unfinished)";
    }
    std::filesystem::remove_all(dir_, ec);
    if (!std::filesystem::create_directory(dir_, ec))
      throw InputError(dir_.string(), "", "cannot create the report folder: " + ec.message());
  }
  ~PartFolder() {
    std::error_code ec;
    if (!committed_) std::filesystem::remove_all(dir_, ec);
  }
  PartFolder(const PartFolder&) = delete;
  PartFolder& operator=(const PartFolder&) = delete;
  const std::filesystem::path& dir() const { return dir_; }
  // "" or one "\nnote: removed ..." line per leftover removed
  const std::string& note() const { return note_; }
  void Commit(const std::filesystem::path& target) {
    std::error_code ec;
    if (std::filesystem::exists(target, ec)) {
      std::filesystem::path old = target;
      old += ".old-" + std::to_string(::getpid());
      std::filesystem::rename(target, old, ec);
      if (ec) throw InputError(target.string(), "", "cannot replace the folder: " + ec.message());
      std::filesystem::remove_all(old, ec);
    }
    std::filesystem::rename(dir_, target, ec);
    if (ec) throw InputError(target.string(), "", "cannot move the report into place: " + ec.message());
    committed_ = true;
  }

 private:
  std::filesystem::path dir_;
  std::string note_;
  bool committed_ = false;
};

// Refuses a target that exists and is neither empty nor a report folder
// (one with an index.md), so that -o never replaces other work.
inline void CheckReportTarget(const std::filesystem::path& target) {
  std::error_code ec;
  if (std::filesystem::exists(target, ec) &&
      !(std::filesystem::is_directory(target, ec) &&
        (std::filesystem::is_empty(target, ec) || std::filesystem::exists(target / "index.md", ec))))
    throw InputError(target.string(), "", "exists and is not a report folder (choose another -o)");
}

}  // namespace flange::renders
