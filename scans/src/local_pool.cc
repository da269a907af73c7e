#include "flange/scans/local_pool.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>

#include "flange/formats/atomic_file.h"
#include "flange/runtime/contact/hertz.h"
#include "flange/scans/case_run.h"

namespace flange::scans {
namespace {

std::filesystem::path RecordPath(const std::filesystem::path& folder, const ScanCase& c) {
  std::filesystem::path p = folder / CaseResultsName(c);
  p.replace_extension(".record");
  return p;
}

// In the worker: the case, its record beside its results, and out.
[[noreturn]] void Work(const ScanDefinition& d, const ScanCase& c, const std::filesystem::path& folder) {
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  int code = 0;
  try {
    const CaseRecord r = RunCase(d, c, folder);
    WriteTextAtomically(RecordPath(folder, c), RecordLine(r) + "\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scan: case %d: %s\n", c.id, e.what());
    code = 3;
  }
  std::fflush(nullptr);
  _exit(code);
}

CaseRecord Failed(const ScanDefinition& d, const ScanCase& c, const std::string& why) {
  CaseRecord r;
  r.id = c.id;
  r.key = c.key;
  r.status = "failed: " + why;
  r.values.assign(d.quantities.size(), std::numeric_limits<double>::quiet_NaN());
  r.units.assign(d.quantities.size(), "");
  return r;
}

}  // namespace

int MachineCores() {
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

int RunLocal(const ScanDefinition& d, const std::vector<const ScanCase*>& pending, const std::filesystem::path& folder,
             int jobs, const std::function<void(const CaseRecord&)>& done, const std::atomic<bool>* stop) {
  std::map<pid_t, const ScanCase*> running;
  std::size_t next = 0;
  int recorded = 0;
  bool stopping = false;
  std::fflush(nullptr);  // nothing buffered is written twice by the workers
  // the runtime's tables built once on first use (the Hertz coefficients,
  // 40 ms) are built here, so that every worker inherits them
  (void)runtime::Hertz(1.0, 2.0, 1e4, runtime::Material{});
  while (next < pending.size() || !running.empty()) {
    if (!stopping && stop && stop->load()) {
      stopping = true;
      for (const auto& [pid, c] : running) kill(pid, SIGTERM);
    }
    while (!stopping && next < pending.size() && static_cast<int>(running.size()) < jobs) {
      const ScanCase* c = pending[next++];
      const pid_t pid = fork();
      if (pid < 0) {
        done(Failed(d, *c, std::string("cannot start a worker: ") + std::strerror(errno)));
        ++recorded;
        continue;
      }
      if (pid == 0) Work(d, *c, folder);
      running[pid] = c;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const ScanCase& c = *it->second;
    running.erase(it);
    const std::filesystem::path rec = RecordPath(folder, c);
    std::optional<CaseRecord> r;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      try {
        r = ParseRecordLine(ReadTextFile(rec));
      } catch (const std::exception&) {}
    }
    std::error_code ec;
    std::filesystem::remove(rec, ec);
    if (stopping && !r) continue;  // interrupted: run again when the scan is started again
    if (!r) {
      const std::string why =
          WIFSIGNALED(status) ? std::string("its worker process was killed by signal ") + strsignal(WTERMSIG(status))
                              : "its worker process exited with status " + std::to_string(WEXITSTATUS(status));
      r = Failed(d, c, why);
    }
    done(*r);
    ++recorded;
  }
  return recorded;
}

}  // namespace flange::scans
