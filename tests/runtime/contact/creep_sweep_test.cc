// Tests for runtime/contact/creep_sweep: a sweep is the one-point
// evaluation repeated with the swept input set, so every point must equal
// EvaluateCreep of that point exactly (the same arithmetic), and the
// settings travel into the curves' numbers.
#include "flange/runtime/contact/creep_sweep.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace flange::runtime {
namespace {

TEST(CreepSweep, EveryPointIsTheOnePointEvaluation) {
  CreepCase c;
  c.curvatures = CurvaturesFromRadii(0.46, 0.0, 0.3);
  c.normal_force = 8e4;
  c.creepage.xi = 1e-3;
  c.creepage.phi = 0.1;
  CreepSettings s;
  const std::vector<CreepModel> models = {CreepModel::kLinearKalker, CreepModel::kFastsim, CreepModel::kPolach};
  const std::vector<double> loads = {4e4, 8e4, 1.2e5};
  const CreepCurvesData d = SweepCreep(c, models, s, "load", loads, "radii");
  ASSERT_EQ(d.curves.size(), 3u);
  EXPECT_EQ(d.swept, "load");
  EXPECT_EQ(d.source, "radii");
  for (std::size_t i = 0; i < loads.size(); ++i) {
    CreepCase p = c;
    p.normal_force = loads[i];
    const CreepEvaluation e = EvaluateCreep(p, models, s);
    EXPECT_EQ(d.normal_force[i], loads[i]);
    EXPECT_EQ(d.a[i], e.patch.a);
    EXPECT_EQ(d.approach[i], e.patch.penetration);
    EXPECT_EQ(d.c22[i], e.kalker.c22);
    for (std::size_t k = 0; k < models.size(); ++k) {
      EXPECT_EQ(d.curves[k].fx[i], e.models[k].force.fx) << k;
      EXPECT_EQ(d.curves[k].fy[i], e.models[k].force.fy) << k;
    }
  }
  // moments where the model has one (Kalker, FASTSIM), adhesion for FASTSIM only
  EXPECT_EQ(d.curves[0].mz.size(), 3u);
  EXPECT_EQ(d.curves[1].adhesion.size(), 3u);
  EXPECT_TRUE(d.curves[2].mz.empty());
  EXPECT_EQ(d.numbers.at("poisson"), s.material.poisson);
  // friction is a setting, swept the same way
  const CreepCurvesData f = SweepCreep(c, models, s, "friction", {0.1, 0.4}, "radii");
  EXPECT_EQ(f.friction[1], 0.4);
  EXPECT_THROW(SweepCreep(c, models, s, "speed", {1.0}, ""), std::invalid_argument);
}

}  // namespace
}  // namespace flange::runtime
