// One wheel-rail contact on its own (flange creep): the Hertz patch from
// curvatures, radii or a contact table's entry, and the creep forces of
// every creep model for it (§1.3.1.2.2), as the run computes them.
//
// Units SI: curvatures 1/m, lengths m, forces N, moments N m, spin 1/m.
#pragma once
#include <string>
#include <vector>

#include "flange/runtime/contact/contact_table.h"
#include "flange/runtime/contact/creep_force.h"
#include "flange/runtime/contact/hertz.h"
#include "flange/runtime/contact/kalker_coefficients.h"

namespace flange::runtime {

// The models (CreepModel of creep_force.h) by the names scenarios use.
const char* CreepModelName(CreepModel m);  // "kalker", "fastsim", ...
// Throws std::invalid_argument naming the known models.
CreepModel ParseCreepModel(const std::string& name);
// "kalker,fastsim" -> the models in that order; duplicates refused.
std::vector<CreepModel> ParseCreepModels(const std::string& list);

// The half sums A (along the rolling direction) and B (across it) of the
// principal relative curvatures that Hertz() takes.
struct PatchCurvatures {
  double a = 0, b = 0;
};

// From radii: the wheel's rolling radius (> 0), its profile radius across
// the rail (convex > 0, concave < 0 as in a flange root, 0 for a straight
// profile) and the rail's crown radius (> 0, 0 for flat); the rail is
// straight along the track. Throws std::invalid_argument when the lateral
// sum is not positive (conformal or no Hertz contact).
PatchCurvatures CurvaturesFromRadii(double wheel_rolling_radius, double wheel_profile_radius, double rail_radius);

// From a contact-table entry (kCurvatureRolling, kCurvatureWheel,
// kCurvatureRail), clamped as the run does: the rolling curvature to at
// least 1e-6 1/m and the lateral sum to at least 2 % of A, so that a
// flat or conformal entry still gives a (long, narrow) patch.
PatchCurvatures CurvaturesFromContact(const ContactCandidate& c);

// The normal force that gives Hertz approach `approach` (m, > 0):
// delta ~ N^(2/3) exactly.
double NormalForceForApproach(const PatchCurvatures& k, double approach, const Material& material);

struct CreepSettings {
  Material material;
  double friction = 0.3;
  double speed = 20.0;  // m/s: Minov's chi (Table 1.2)
  CreepModelOptions models;
};

// The patch either from curvatures (semi_axis_a == 0) or given directly.
struct CreepCase {
  PatchCurvatures curvatures;
  double semi_axis_a = 0, semi_axis_b = 0;  // m; both > 0 to bypass Hertz
  double normal_force = 0;                  // N, > 0
  Creepage creepage;
};

struct ModelForce {
  CreepModel model = CreepModel::kLinearKalker;
  CreepForce force;
  double moment = 0;          // spin moment about the normal (N m) where the model has one
  bool has_moment = false;    // linear Kalker and FASTSIM
  bool has_adhesion = false;  // FASTSIM: share of sticking elements in force.adhesion_fraction
};

struct CreepEvaluation {
  HertzPatch patch;        // penetration 0 and m = n = 0 when the semi-axes were given
  bool from_hertz = true;  // false: semi-axes given, no approach known
  KalkerCoefficients kalker;
  std::vector<ModelForce> models;  // in the order asked for
};

// Throws std::invalid_argument for a non-positive or non-finite load,
// semi-axis or curvature, a Poisson ratio outside (0, 0.5), a negative
// friction coefficient or non-finite creepages.
CreepEvaluation EvaluateCreep(const CreepCase& c, const std::vector<CreepModel>& models, const CreepSettings& s);

// Checks of the settings alone (same messages).
void CheckCreepSettings(const CreepSettings& s);

}  // namespace flange::runtime
