// The inputs a scan prepares (contact tables, irregularities): each
// distinct one built once by the flange command that makes it, into the
// scan folder's prepared/ (named by its key, beside a .txt with its command
// line), and reused by every case, and by later scans in the same folder,
// that need it.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "flange/scans/scan_cases.h"

namespace flange::scans {

struct PreparationCounts {
  int distinct = 0;  // different inputs the cases need
  int built = 0;     // made now
  int cached = 0;    // found in prepared/
  int uses = 0;      // case x input pairs served
};

// prepared/<file_name> of the folder.
std::filesystem::path PreparedPath(const std::filesystem::path& folder, const PreparedInput& in);

// Builds what is missing with `flange` (the binary), run in the scan file's
// folder so that relative profile names are the scan file's. Throws
// InputError naming the scan file's [prepare.*] line and the command's own
// one-line error when a command fails. progress: one line per input built
// (may be empty).
PreparationCounts PrepareInputs(const ScanDefinition& d, const std::vector<ScanCase>& cases,
                                const std::filesystem::path& folder, const std::filesystem::path& flange,
                                const std::function<void(const std::string&)>& progress);

}  // namespace flange::scans
