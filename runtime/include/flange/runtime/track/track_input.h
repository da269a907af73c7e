// The track as a run sees it: the ideal geometry, the irregularities, the
// rails' stiffness, friction and profiles along it, and where the vehicle
// starts on it.
#pragma once
#include "flange/runtime/track/rack_sections.h"
#include "flange/runtime/track/rail_friction.h"
#include "flange/runtime/track/rail_irregularities.h"
#include "flange/runtime/track/rail_motion.h"
#include "flange/runtime/track/rail_stiffness.h"
#include "flange/runtime/track/rail_tables.h"
#include "flange/runtime/track/track_geometry.h"
#include "flange/runtime/track/track_stiffness.h"

namespace flange::runtime {

// Where the vehicle runs: the ideal track, the irregularities and the arc
// length of the vehicle frame's origin at t = 0.
struct TrackInput {
  TrackGeometry geometry;               // tangent unless given
  RailIrregularities irregularities;    // none unless given
  RailMotion motion;                    // rails moved by expressions or point lists, added to the irregularities
  RailStiffness stiffness;              // the contact settings' constants unless given
  ProgrammedTrackStiffness programmed;  // stiffness and damping as expressions of s, over the file's
  RailFriction friction;                // the contact settings' friction law's f_r, f_s unless given
  RailTables rail_tables;               // rail profiles changing along the track; none: the contact tables' rails
  RackSections rack;                    // a cog railway's rack (the vehicle's [[rack]] pinions); none: everywhere
  double start = 0;                     // m
};

}  // namespace flange::runtime
