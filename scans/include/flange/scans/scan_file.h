// Scan files (TOML, docs/commands/scan.md): a base scenario, the overrides
// every case shares, the inputs prepared per distinct combination (contact
// tables, irregularities), the parameters varied and the quantities
// collected per case (§1.6: scanning of operating conditions, Table 1.9;
// the full factorial experiment of §1.6.2).
//
// Read strictly (formats/toml_input.h): unknown keys, empty lists, a range
// that gives no value, a zip of unequal lengths, a parameter named twice
// and a quantity without a variable are refused with one line naming the
// file and line.
#pragma once
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "flange/analysis/functionals.h"

namespace flange::scans {

// One level of a parameter.
struct Value {
  std::string text;              // as given to --set or to the preparing command ("120", "s1002", "[0, 0, 2]")
  std::optional<double> number;  // when it is a number
  bool flag = false;             // a boolean (preparing commands: --option alone when true)
};

// A varied key: a scenario or vehicle key (the --set paths, "run.speed_kmh",
// "vehicle.kz1") or an option of a prepared input ("prepare.contact_table.wheel").
struct Parameter {
  std::string key;
  std::vector<Value> values;
  std::string zip;  // the key of an earlier parameter it moves with ("": a factor of its own)
  std::size_t line = 0;
};

// An input built by a flange command once per distinct set of options:
// `command` ("contact-table" or "irregularities") with `options` (long
// option names without "--"), the result given to every case as `sets`.
struct Prepare {
  std::string name;     // "contact_table", "irregularities" (the section)
  std::string command;  // "contact-table", "irregularities"
  std::string sets;     // the scenario key it fills: "contact.table", "irregularities.file"
  std::vector<std::pair<std::string, Value>> options;
  std::size_t line = 0;
};

// A number collected per case.
struct Quantity {
  enum class Kind {
    kFunctional,  // a functional of a results series (max over the series a pattern matches)
    kComfort,     // a comfort index at a sensor (flange comfort)
    kRun          // what every run reports (status line values, below)
  };
  Kind kind = Kind::kFunctional;
  std::string name;  // the summary's column: letters, digits, '_', '.', '-'
  std::size_t line = 0;
  // kFunctional
  std::string variable;  // results path, * and ? within a part
  analysis::Functional functional;
  bool smallest = false;    // of the matched series the smallest value (default for min-type functionals)
  double from = 1, to = 0;  // window along the distance (m); from > to: the whole record
  double lowpass = 0;       // Hz, 0: none
  double sliding = 0;       // m, 0: none
  // kComfort: nmv, nvd, sperling_lateral, sperling_vertical, cc_x_max, cc_y_max, cc_z_max
  std::string comfort, sensor;
  // kRun: simulated, max_lateral, max_Q, max_Y, max_L_over_V, min_safety_factor
  std::string run;
};

struct ScanDefinition {
  std::filesystem::path file;      // the scan file, absolute
  std::filesystem::path scenario;  // the base scenario, absolute
  std::vector<std::string> sets;   // overrides of every case ("run.duration=2")
  std::vector<Prepare> prepare;
  std::vector<Parameter> parameters;
  std::vector<Quantity> quantities;  // the run quantities first, then the file's
  std::string text;                  // the scan file as read
};

// The run quantities every case reports, in the summary's order.
const std::vector<std::string>& RunQuantityNames();

// Throws InputError (file and line) for a malformed scan file.
ScanDefinition ReadScanFile(const std::filesystem::path& file);

}  // namespace flange::scans
