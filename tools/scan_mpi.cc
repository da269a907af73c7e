#include "scan_mpi.h"

#include <mpi.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_common.h"
#include "flange/formats/error.h"
#include "flange/scans/case_run.h"
#include "flange/scans/scan.h"

namespace flange::cli {
namespace {

constexpr int kTagRecord = 1;  // worker -> rank 0: the last case's record ("" at the start)
constexpr int kTagCase = 2;    // rank 0 -> worker: the next case's number, 0: stop
constexpr useconds_t kPoll = 2000;

void Wait(MPI_Request* req) {
  int flag = 0;
  for (;;) {
    MPI_Test(req, &flag, MPI_STATUS_IGNORE);
    if (flag) return;
    usleep(kPoll);
  }
}

// Rank 0: answers every request with a case of `pending` (or 0 once none is
// left), recording what comes back, until every worker has been stopped.
// Rank 0 runs cases too, on a thread of its own that makes no MPI calls
// (MPI_THREAD_FUNNELED); the cases and the journal are shared under a lock.
void Dispatch(scans::Scan* scan, const std::vector<const scans::ScanCase*>& pending, int workers, bool quiet) {
  std::size_t next = 0;
  std::mutex lock;
  auto record = [&](const scans::CaseRecord& r) {
    const std::string progress = scan->Record(r);
    if (!quiet) std::cerr << progress << "\n";
  };
  std::thread own([&] {
    for (;;) {
      const scans::ScanCase* c = nullptr;
      {
        const std::lock_guard<std::mutex> g(lock);
        if (next < pending.size()) c = pending[next++];
      }
      if (!c) return;
      const scans::CaseRecord r = scans::RunCase(scan->definition(), *c, scan->folder());
      const std::lock_guard<std::mutex> g(lock);
      record(r);
    }
  });
  while (workers > 0) {
    MPI_Status st;
    int flag = 0;
    while (!flag) {
      MPI_Iprobe(MPI_ANY_SOURCE, kTagRecord, MPI_COMM_WORLD, &flag, &st);
      if (!flag) usleep(kPoll);
    }
    int len = 0;
    MPI_Get_count(&st, MPI_CHAR, &len);
    std::string line(static_cast<std::size_t>(len), '\0');
    MPI_Recv(line.data(), len, MPI_CHAR, st.MPI_SOURCE, kTagRecord, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    int id = 0;
    {
      const std::lock_guard<std::mutex> g(lock);
      if (len > 0)
        if (const std::optional<scans::CaseRecord> r = scans::ParseRecordLine(line)) record(*r);
      if (next < pending.size()) id = pending[next++]->id;
    }
    MPI_Send(&id, 1, MPI_INT, st.MPI_SOURCE, kTagCase, MPI_COMM_WORLD);
    if (id == 0) --workers;
  }
  own.join();
}

// Other ranks: ask, run, send the record back, until told to stop.
void Serve(const scans::ScanDefinition& d, const std::vector<scans::ScanCase>& cases,
           const std::filesystem::path& folder) {
  std::string record;
  for (;;) {
    MPI_Send(record.data(), static_cast<int>(record.size()), MPI_CHAR, 0, kTagRecord, MPI_COMM_WORLD);
    int id = 0;
    MPI_Request req;
    MPI_Irecv(&id, 1, MPI_INT, 0, kTagCase, MPI_COMM_WORLD, &req);
    Wait(&req);
    if (id <= 0 || id > static_cast<int>(cases.size())) return;
    record = scans::RecordLine(scans::RunCase(d, cases[static_cast<std::size_t>(id - 1)], folder));
  }
}

int Coordinate(const ScanRequest& q, int size) {
  std::unique_ptr<scans::Scan> scan;
  int code = kExitOk;
  std::vector<const scans::ScanCase*> pending;
  try {
    scan = std::make_unique<scans::Scan>(q.file, q.folder);
    const scans::PreparationCounts p = scan->Prepare(q.flange, [&](const std::string& s) {
      if (!q.quiet) std::cerr << s << "\n";
    });
    pending = scan->Pending();
    if (!q.quiet)
      std::cerr << "scan: " << scan->cases().size() << " cases, " << pending.size() << " to run on " << size
                << " MPI rank(s); prepared inputs: " << p.distinct << " (" << p.built << " built, " << p.cached
                << " cached)\n";
    if (q.dry_run) pending.clear();
  } catch (const std::exception& e) {
    std::cerr << "flange: " << e.what() << "\n";
    code = dynamic_cast<const InputError*>(&e) || dynamic_cast<const std::invalid_argument*>(&e) ? kExitBadInput
                                                                                                 : kExitInternal;
    scan.reset();
    pending.clear();
  }
  Dispatch(scan.get(), pending, size - 1, q.quiet);
  if (scan && !q.dry_run) std::cout << FinishScan(*scan, q.json) << "\n";
  return code;
}

}  // namespace

std::string FinishScan(scans::Scan& scan, bool json) {
  const std::string line = scan.Finish();
  if (!json) return line;
  nlohmann::json j;
  j["cases"] = scan.cases().size();
  j["journaled"] = scan.journaled();
  j["not_completed"] = scan.failed();
  j["summary_h5"] = (scan.folder() / "summary.h5").string();
  j["summary_csv"] = (scan.folder() / "summary.csv").string();
  return j.dump(2);
}

bool LaunchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

int RunScanMpi(const ScanRequest& q) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int code = kExitOk;
  if (rank == 0) {
    code = Coordinate(q, size);
  } else {
    try {
      // the cases as rank 0 reads them (the same file, the same expansion)
      const scans::ScanDefinition d = scans::ReadScanFile(q.file);
      Serve(d, scans::ExpandCases(d), std::filesystem::absolute(q.folder).lexically_normal());
    } catch (const std::exception&) {
      // rank 0 reports the same error; this rank still answers it
      std::string none;
      MPI_Send(none.data(), 0, MPI_CHAR, 0, kTagRecord, MPI_COMM_WORLD);
      int id = 0;
      MPI_Request req;
      MPI_Irecv(&id, 1, MPI_INT, 0, kTagCase, MPI_COMM_WORLD, &req);
      Wait(&req);
    }
  }
  MPI_Finalize();
  return code;
}

}  // namespace flange::cli
