// `flange scan` under mpirun (OpenMPI): rank 0 prepares and checks, then
// runs cases on a thread of its own while it hands out the others one at a
// time as ranks ask for them (dynamic: a slow case holds up one rank only),
// journals each record it gets back and writes the summary; the other ranks
// run the cases they are given in their own process (mpirun -n N: N cases
// at a time). Waits poll with short sleeps, so a rank that waits takes no core
// from one that runs. The only translation unit that includes MPI.
#pragma once
#include <filesystem>
#include <string>

namespace flange::scans {
class Scan;
}  // namespace flange::scans

namespace flange::cli {

// Launched by mpirun (or srun): one of OpenMPI's, PMIx's or Slurm's PMI
// rank variables is set.
bool LaunchedByMpi();

struct ScanRequest {
  std::filesystem::path file, folder, flange;
  bool quiet = false, dry_run = false;
  bool json = false;  // the closing summary as JSON
};

// Writes the scan's summary and gives its closing line (or, with json,
// the same counts and files as JSON).
std::string FinishScan(scans::Scan& scan, bool json);

// Runs the scan over the MPI ranks; the exit code of this rank.
int RunScanMpi(const ScanRequest& request);

}  // namespace flange::cli
