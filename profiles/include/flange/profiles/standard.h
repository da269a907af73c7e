// Standard wheel and rail profiles generated from their published analytic
// definitions (never from copied point lists).
#pragma once

#include <string>
#include <vector>

#include "flange/formats/profile_file.h"
#include "flange/profiles/piecewise.h"

namespace flange {

struct StandardProfileInfo {
  std::string name;                  // lowercase id, e.g. "s1002"
  std::vector<std::string> aliases;  // e.g. {"uic60"}
  ProfileKind kind;
  std::string title;   // human name
  std::string source;  // where the definition comes from
};

const std::vector<StandardProfileInfo>& StandardProfiles();

// Looks a profile up by name or alias (case-insensitive); throws InputError
// listing the known names when there is none.
const StandardProfileInfo& FindStandardProfile(const std::string& name);

// The analytic definition (sections in the SCW / SCR frame, mm).
PiecewiseProfile StandardDefinition(const std::string& name);

// Sampled points (arc-length step, mm) with name, kind, source and frame.
ProfileData MakeStandardProfile(const std::string& name, double step_mm = 0.25);

// Individual definitions (standard/*.cc).
PiecewiseProfile S1002Definition();
PiecewiseProfile Rail60E1Definition();
PiecewiseProfile Rail54E1Definition();
PiecewiseProfile ConedWheelDefinition(double cone);  // e.g. 1/20, 1/40

// Frame descriptions written into profile headers.
extern const char* const kWheelFrame;
extern const char* const kRailFrame;

}  // namespace flange
