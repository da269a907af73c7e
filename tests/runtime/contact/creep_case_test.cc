// Tests for runtime/creep_case (flange creep's computation): curvatures from
// radii and from a table entry, the load from an approach, and one contact
// evaluated by every model exactly as the models alone give it.
#include "flange/runtime/contact/creep_case.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flange::runtime {
namespace {

TEST(CreepCase, CurvaturesFromRadii) {
  // A = 1 / (2 r) along the rolling direction (straight rail), B the half
  // sum of the profile and crown curvatures across it
  const PatchCurvatures k = CurvaturesFromRadii(0.46, 0.5, 0.3);
  EXPECT_DOUBLE_EQ(k.a, 0.5 / 0.46);
  EXPECT_DOUBLE_EQ(k.b, 0.5 * (1.0 / 0.5 + 1.0 / 0.3));
  // a straight profile on a 300 mm crown; a concave flange root (-0.5 m) on it
  EXPECT_DOUBLE_EQ(CurvaturesFromRadii(0.46, 0.0, 0.3).b, 0.5 / 0.3);
  EXPECT_NEAR(CurvaturesFromRadii(0.46, -0.5, 0.3).b, 0.5 * (1.0 / 0.3 - 2.0), 1e-12);
  // conformal (equal and opposite), concave beyond, and flat on flat have no Hertz contact
  EXPECT_THROW(CurvaturesFromRadii(0.46, -0.3, 0.3), std::invalid_argument);
  EXPECT_THROW(CurvaturesFromRadii(0.46, -0.2, 0.3), std::invalid_argument);
  EXPECT_THROW(CurvaturesFromRadii(0.46, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(CurvaturesFromRadii(0.0, 0.5, 0.3), std::invalid_argument);
  EXPECT_THROW(CurvaturesFromRadii(0.46, NAN, 0.3), std::invalid_argument);
  EXPECT_THROW(CurvaturesFromRadii(0.46, 0.5, -0.3), std::invalid_argument);
}

TEST(CreepCase, CurvaturesFromATableEntryAreClampedAsTheRunDoes) {
  ContactCandidate c;
  c.value[kCurvatureRolling] = 2.0;
  c.value[kCurvatureWheel] = 1.0;
  c.value[kCurvatureRail] = 3.0;
  PatchCurvatures k = CurvaturesFromContact(c);
  EXPECT_DOUBLE_EQ(k.a, 1.0);
  EXPECT_DOUBLE_EQ(k.b, 2.0);
  // a conformal entry still gives a long, narrow patch: the lateral sum
  // held at 2 % of A, so B = 0.01 A
  c.value[kCurvatureWheel] = -3.0;
  k = CurvaturesFromContact(c);
  EXPECT_DOUBLE_EQ(k.b, 0.01);
}

TEST(CreepCase, LoadFromApproachInvertsHertz) {
  const PatchCurvatures k = CurvaturesFromRadii(0.46, 0.0, 0.3);
  const Material steel;
  for (double n : {1e3, 5e4, 1.2e5}) {
    const double delta = Hertz(k.a, k.b, n, steel).penetration;
    EXPECT_NEAR(NormalForceForApproach(k, delta, steel) / n, 1.0, 1e-6) << n;
  }
  EXPECT_THROW(NormalForceForApproach(k, 0.0, steel), std::invalid_argument);
  EXPECT_THROW(NormalForceForApproach(k, -1e-5, steel), std::invalid_argument);
}

TEST(CreepCase, EveryModelAsTheModelsAloneGiveIt) {
  CreepCase c;
  c.curvatures = CurvaturesFromRadii(0.46, 0.0, 0.3);
  c.normal_force = 8e4;
  c.creepage = {5e-4, -1e-3, 0.3};
  CreepSettings s;
  s.friction = 0.35;
  s.speed = 30.0;
  s.models.fastsim = {12, 24};
  s.models.polach.k_a = 0.7;
  const std::vector<CreepModel> models = ParseCreepModels("kalker,fastsim,polach,mueller,minov");
  const CreepEvaluation e = EvaluateCreep(c, models, s);
  ASSERT_EQ(e.models.size(), 5u);
  const HertzPatch h = Hertz(c.curvatures.a, c.curvatures.b, c.normal_force, s.material);
  EXPECT_DOUBLE_EQ(e.patch.a, h.a);
  EXPECT_DOUBLE_EQ(e.patch.penetration, h.penetration);
  PatchInput in;
  in.a = h.a;
  in.b = h.b;
  in.normal_force = c.normal_force;
  in.friction = s.friction;
  EXPECT_DOUBLE_EQ(e.models[0].force.fy, LinearKalker(in, c.creepage).fy);
  EXPECT_DOUBLE_EQ(e.models[0].moment, LinearKalkerMoment(in, c.creepage));
  EXPECT_DOUBLE_EQ(e.models[1].force.fx, Fastsim(in, c.creepage, {12, 24}).fx);
  EXPECT_DOUBLE_EQ(e.models[1].moment, FastsimMoment(in, c.creepage, {12, 24}));
  EXPECT_DOUBLE_EQ(e.models[2].force.fy, Polach(in, c.creepage, s.models.polach).fy);
  EXPECT_DOUBLE_EQ(e.models[3].force.fx, Mueller(c.normal_force, s.friction, c.creepage).fx);
  EXPECT_DOUBLE_EQ(e.models[4].force.fx, Minov(c.normal_force, s.friction, c.creepage, 30.0).fx);
  EXPECT_TRUE(e.models[0].has_moment && e.models[1].has_moment && e.models[1].has_adhesion);
  EXPECT_FALSE(e.models[2].has_moment || e.models[3].has_moment || e.models[4].has_moment);
  EXPECT_EQ(e.kalker.c33, Kalker(h.a / h.b, 0.28).c33);
}

TEST(CreepCase, SemiAxesGivenDirectly) {
  CreepCase c;
  c.semi_axis_a = 6e-3;
  c.semi_axis_b = 4e-3;
  c.normal_force = 8e4;
  const CreepEvaluation e = EvaluateCreep(c, {CreepModel::kLinearKalker}, {});
  EXPECT_FALSE(e.from_hertz);
  EXPECT_DOUBLE_EQ(e.patch.max_pressure, 3.0 * 8e4 / (2.0 * std::numbers::pi * 6e-3 * 4e-3));
  EXPECT_DOUBLE_EQ(e.kalker.c11, Kalker(1.5, 0.28).c11);
}

TEST(CreepCase, BadInputsAreRefused) {
  CreepCase c;
  c.curvatures = {1.0, 2.0};
  c.normal_force = 1e4;
  const std::vector<CreepModel> k = {CreepModel::kLinearKalker};
  auto refused = [&](CreepCase cc, CreepSettings s) { EXPECT_THROW(EvaluateCreep(cc, k, s), std::invalid_argument); };
  CreepCase bad = c;
  bad.normal_force = 0.0;
  refused(bad, {});
  bad.normal_force = NAN;
  refused(bad, {});
  bad = c;
  bad.curvatures.b = -1.0;
  refused(bad, {});
  bad = c;
  bad.creepage.eta = INFINITY;
  refused(bad, {});
  bad = c;
  bad.semi_axis_a = 1e-3;  // b missing
  refused(bad, {});
  CreepSettings s;
  s.material.poisson = 0.5;
  refused(c, s);
  s = {};
  s.friction = -0.1;
  refused(c, s);
  s = {};
  s.models.fastsim.strips = 0;
  refused(c, s);
  EXPECT_THROW(ParseCreepModels("kalker,kalker"), std::invalid_argument);
  EXPECT_THROW(ParseCreepModels("carter"), std::invalid_argument);
  EXPECT_THROW(ParseCreepModels(""), std::invalid_argument);
}

}  // namespace
}  // namespace flange::runtime
