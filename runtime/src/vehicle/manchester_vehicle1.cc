#include "flange/runtime/vehicle/manchester_vehicle1.h"

#include <cmath>
#include <string>

namespace flange::runtime {

using Vec3 = Eigen::Vector3d;

VehicleModel ManchesterVehicle1() {
  // Iwnicki (ed.), "Manchester Benchmarks for Rail Vehicle Simulation", VSD 30
  // (1998) 295-313: masses, inertias, geometry and suspension per
  // runtime/vehicles/sources/manchester-vehicle1.md
  VehicleModel m;
  m.name = "Manchester benchmark Vehicle 1";
  m.wheel_profile = "s1002";  // on UIC60, EN 13674-1's 60E1
  m.rail_profile = "60e1";
  m.bodies.push_back({"car body", 32000.0, 56800.0, 1970000.0, 1970000.0, Vec3(0.0, 0.0, 1.8), false});
  const double bogie_x[2] = {9.5, -9.5};
  for (int b = 0; b < 2; ++b)
    m.bodies.push_back(
        {b == 0 ? "front bogie" : "rear bogie", 2615.0, 1722.0, 1476.0, 3067.0, Vec3(bogie_x[b], 0.0, 0.6), false});
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 2; ++a)
      m.bodies.push_back({"wheelset " + std::to_string(2 * b + a + 1), 1813.0, 1120.0, 112.0, 1120.0,
                          Vec3(bogie_x[b] + (a == 0 ? 1.28 : -1.28), 0.0, 0.46), true});
  for (int b = 0; b < 2; ++b) {
    const int bogie = 1 + b;
    for (int a = 0; a < 2; ++a) {
      const int ws = 3 + 2 * b + a;
      for (double y : {1.0, -1.0}) {
        // primary suspension per axle box at the wheelset centre height
        LinearElement e;
        e.name = "primary " + m.bodies[static_cast<std::size_t>(ws)].name + (y > 0 ? " left" : " right");
        e.stage = "primary";
        e.body_a = ws;
        e.body_b = bogie;
        e.point = Vec3(m.bodies[static_cast<std::size_t>(ws)].position.x(), y, 0.46);
        e.stiffness = Vec3(31.391e6, 3.884e6, 1.22e6);
        e.damping = Vec3(15e3, 2e3, 4e3);
        m.elements.push_back(e);
      }
    }
    for (double y : {1.0, -1.0}) {
      // secondary suspension per bogie side; anti-roll bar (940 kN m/rad) and
      // bogie yaw stiffness (10.5 kN m/rad) shared by the two sides
      LinearElement e;
      e.name =
          std::string("secondary ") + m.bodies[static_cast<std::size_t>(bogie)].name + (y > 0 ? " left" : " right");
      e.stage = "secondary";
      e.body_a = bogie;
      e.body_b = 0;
      e.point = Vec3(bogie_x[b], y, 0.8275);
      e.stiffness = Vec3(160e3, 160e3, 430e3);
      e.damping = Vec3(0.0, 32e3, 20e3);
      e.rotational = Vec3(470e3, 0.0, 5.25e3);
      m.elements.push_back(e);
    }
    BumpStop s;
    s.name = "lateral bump stop " + m.bodies[static_cast<std::size_t>(bogie)].name;
    s.stage = "secondary";
    s.body_a = bogie;
    s.body_b = 0;
    s.point = Vec3(bogie_x[b], 0.0, 0.8275);
    s.axis = 1;
    s.clearance = 0.025;
    s.displacement = {0.030, 0.035, 0.040, 0.045, 0.050, 0.055, 0.060, 0.065};
    s.force = {600.0, 1760.0, 3730.0, 6870.0, 11580.0, 17170.0, 29200.0, 230000.0};
    m.stops.push_back(s);
  }
  // ride-comfort points (EN 12299: over the bogie centres and at the centre;
  // the benchmark gives no floor height, so at the car body's CG height)
  m.sensors = {{"car body front", 0, Vec3(9.5, 0.0, 1.8)},
               {"car body centre", 0, Vec3(0.0, 0.0, 1.8)},
               {"car body rear", 0, Vec3(-9.5, 0.0, 1.8)}};
  ComputePreloads(&m);
  return m;
}

}  // namespace flange::runtime
