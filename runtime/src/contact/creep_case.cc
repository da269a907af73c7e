#include "flange/runtime/contact/creep_case.h"

#include "flange/formats/text_fields.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flange::runtime {
namespace {

constexpr CreepModel kModels[] = {CreepModel::kLinearKalker, CreepModel::kFastsim, CreepModel::kPolach,
                                  CreepModel::kMueller, CreepModel::kMinov};

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

const char* CreepModelName(CreepModel m) {
  switch (m) {
    case CreepModel::kLinearKalker:
      return "kalker";
    case CreepModel::kFastsim:
      return "fastsim";
    case CreepModel::kPolach:
      return "polach";
    case CreepModel::kMueller:
      return "mueller";
    case CreepModel::kMinov:
      return "minov";
  }
  return "?";
}

CreepModel ParseCreepModel(const std::string& name) {
  for (CreepModel m : kModels)
    if (name == CreepModelName(m)) return m;
  throw std::invalid_argument("unknown creep model '" + name +
                              "' (expected kalker, fastsim, polach, mueller or minov)");
}

std::vector<CreepModel> ParseCreepModels(const std::string& list) {
  std::vector<CreepModel> out;
  for (std::string_view field : SplitFields(list)) {
    const std::string name(field);
    const CreepModel m = ParseCreepModel(name);
    Require(std::find(out.begin(), out.end(), m) == out.end(), "creep model '" + name + "' named twice");
    out.push_back(m);
  }
  Require(!out.empty(), "no creep model named (expected kalker, fastsim, polach, mueller or minov)");
  return out;
}

PatchCurvatures CurvaturesFromRadii(double rolling, double profile, double rail) {
  Require(Finite(rolling) && rolling > 0.0, "the wheel's rolling radius must be a positive length (m)");
  Require(Finite(profile), "the wheel's profile radius must be finite (m; 0 for a straight profile)");
  Require(Finite(rail) && rail >= 0.0, "the rail's crown radius must be >= 0 (m; 0 for a flat head)");
  const double k_wheel = profile == 0.0 ? 0.0 : 1.0 / profile;
  const double k_rail = rail == 0.0 ? 0.0 : 1.0 / rail;
  const PatchCurvatures k{0.5 / rolling, 0.5 * (k_wheel + k_rail)};
  Require(k.b > 0.0, "the wheel's profile curvature and the rail's crown curvature sum to " +
                         std::to_string(2.0 * k.b) +
                         " 1/m: a conformal or concave pair has no Hertz contact (the sum must be > 0)");
  return k;
}

PatchCurvatures CurvaturesFromContact(const ContactCandidate& c) {
  PatchCurvatures k;
  k.a = 0.5 * std::max(c[kCurvatureRolling], 1e-6);
  k.b = 0.5 * std::max(c[kCurvatureWheel] + c[kCurvatureRail], 0.02 * k.a);
  return k;
}

double NormalForceForApproach(const PatchCurvatures& k, double approach, const Material& material) {
  Require(Finite(approach) && approach > 0.0, "the approach must be a positive length (m)");
  constexpr double kReference = 1.0e4;  // N
  const HertzPatch p = Hertz(k.a, k.b, kReference, material);
  return kReference * std::pow(approach / p.penetration, 1.5);
}

void CheckCreepSettings(const CreepSettings& s) {
  Require(Finite(s.material.young) && s.material.young > 0.0, "Young's modulus must be positive (Pa)");
  Require(Finite(s.material.poisson) && s.material.poisson > 0.0 && s.material.poisson < 0.5,
          "Poisson's ratio must lie in (0, 0.5)");
  Require(Finite(s.friction) && s.friction >= 0.0, "the friction coefficient must be >= 0");
  Require(Finite(s.speed) && s.speed >= 0.0, "the speed must be >= 0 (m/s)");
  const CreepModelOptions& m = s.models;
  Require(m.fastsim.strips >= 1 && m.fastsim.elements >= 1, "FASTSIM needs at least one strip and one element");
  Require(Finite(m.polach.k_a) && m.polach.k_a > 0.0 && Finite(m.polach.k_s) && m.polach.k_s > 0.0,
          "Polach's reduction factors kA and kS must be positive");
  Require(Finite(m.mueller_exponent) && m.mueller_exponent > 0.0, "Mueller's exponent m must be positive");
}

CreepEvaluation EvaluateCreep(const CreepCase& c, const std::vector<CreepModel>& models, const CreepSettings& s) {
  CheckCreepSettings(s);
  Require(Finite(c.normal_force) && c.normal_force > 0.0, "the normal load must be positive (N)");
  Require(Finite(c.creepage.xi) && Finite(c.creepage.eta) && Finite(c.creepage.phi),
          "the creepages and the spin must be finite");
  CreepEvaluation e;
  if (c.semi_axis_a > 0.0 || c.semi_axis_b > 0.0) {
    Require(Finite(c.semi_axis_a) && Finite(c.semi_axis_b) && c.semi_axis_a > 0.0 && c.semi_axis_b > 0.0,
            "both semi-axes must be positive lengths (m)");
    e.from_hertz = false;
    e.patch.a = c.semi_axis_a;
    e.patch.b = c.semi_axis_b;
    e.patch.m = e.patch.n = 0.0;
    e.patch.max_pressure = 3.0 * c.normal_force / (2.0 * std::numbers::pi * c.semi_axis_a * c.semi_axis_b);
  } else {
    Require(Finite(c.curvatures.a) && Finite(c.curvatures.b) && c.curvatures.a > 0.0 && c.curvatures.b > 0.0,
            "the curvature sums A and B must be positive (1/m)");
    e.patch = Hertz(c.curvatures.a, c.curvatures.b, c.normal_force, s.material);
  }
  e.kalker = Kalker(e.patch.a / e.patch.b, s.material.poisson);
  PatchInput in;
  in.a = e.patch.a;
  in.b = e.patch.b;
  in.normal_force = c.normal_force;
  in.friction = s.friction;
  in.material = s.material;
  for (CreepModel m : models) {
    ModelForce f;
    f.model = m;
    f.force = ModelCreepForce(m, in, c.creepage, s.models, s.speed);
    if (m == CreepModel::kLinearKalker) f.moment = LinearKalkerMoment(in, c.creepage);
    if (m == CreepModel::kFastsim) f.moment = FastsimMoment(in, c.creepage, s.models.fastsim);
    f.has_moment = m == CreepModel::kLinearKalker || m == CreepModel::kFastsim;
    f.has_adhesion = m == CreepModel::kFastsim;
    e.models.push_back(f);
  }
  return e;
}

}  // namespace flange::runtime
