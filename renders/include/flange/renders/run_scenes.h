// The scenes of a run for snapshots (snapshot.h): a results file read once
// (every body's motion, the track under each wheelset, the irregularities
// as the wheels ran over them, the contact forces when asked) and the
// profiles of its contact table; the scene at any output time.
#pragma once
#include <memory>
#include <string>

#include "flange/renders/snapshot.h"

namespace flange::renders {

class RunScenes {
 public:
  // table: the run's contact table (empty: the one the results name,
  // relative to the results' folder if it is not where it was). Throws
  // InputError (no bodies, no table, a malformed file).
  RunScenes(const std::string& results, const std::string& table);
  ~RunScenes();
  RunScenes(const RunScenes&) = delete;
  RunScenes& operator=(const RunScenes&) = delete;
  // a body by its results group name (spaces as '_')
  bool HasBody(const std::string& name) const;
  double first() const;  // s, the first output time
  double last() const;   // s, the last
  // reads the contact points' datasets (for force arrows)
  void ReadContacts();
  // the scene at the output step nearest t (s); InputError outside the run
  SnapshotScene At(double t) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flange::renders
