// The spectra of an irregularity realisation against the spectrum it was
// made from (what `flange irregularities check` and `flange plot
// irregularities` show): per component, the Welch estimate past the ramp
// and the target PSD at the same wavenumbers.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "flange/formats/irregularity_file.h"
#include "flange/tracks/spectrum.h"
#include "flange/tracks/welch.h"

namespace flange::tracks {

struct ComponentSpectra {
  Component component = kVerticalHalfSum;
  std::vector<double> signal;  // the component's samples past the ramp, divided by its scale (m)
  bool has_target = false;     // false: the spectrum gives this component no variance
  PsdEstimate estimate;        // empty without a target
  std::vector<double> target;  // target PSD at estimate.omega (m^2/(rad/m))
};

struct RealisationSpectra {
  std::string spectrum;  // its name, as in the file
  std::unique_ptr<Spectrum> target;
  double omega_min = 0, omega_max = 0;  // the band it was synthesised in (rad/m)
  std::size_t segment = 0;              // Welch segment (samples), four Lmax at least
  bool deterministic = false;           // deterministic shapes were added (they add to the estimate)
  std::vector<ComponentSpectra> components;
};

// Throws InputError naming the file when it was not made from a spectrum,
// lacks an attribute or is too short for a Welch estimate down to Lmax.
RealisationSpectra EstimateSpectra(const IrregularityFileData& d, const std::string& file);

}  // namespace flange::tracks
