// final: the shell plus the objects the user keeps (their decision where they
// took one, the suggestion otherwise).
#pragma once

#include <map>
#include <string>

#include "geometry.h"
#include "pipeline_inputs.h"

namespace holo {

class Pipeline;
struct StageDef;

// What the exported building model makes of the room (IFC, the floor plan):
// the scan sees only the inner faces, so the walls' and slabs' depth is chosen.
struct FinalOptions {
  double wall_thickness = 0.15;  // m: walls grow outwards from the scanned face by this...
  double measured_wall = 0.5;    // m: ...unless its far face was seen within this (0: never)
  double far_face_angle = 3;     // deg: a far face this near parallel to the wall...
  double far_face_seen = 0.3;    // ...seen along this share of it, from the other side
  double slab_thickness = 0.2;   // m: the floor slab below the floor, the ceiling's above
};

struct FinalOut {
  static constexpr const char* kStage = "final";
  FinalOptions options;                       // what the run used (the exports read them)
  Mesh model;                                 // aligned frame, one group per segment and object
  std::map<std::string, Decision> decisions;  // object id -> the decision used
};

StageDef final_stage();

}  // namespace holo
