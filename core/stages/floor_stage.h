// floor: horizontal planes found by RANSAC, each judged as floor or ceiling by
// its seen area and by where the rest of the scan lies (the room is above the
// floor and below the ceiling). HoloLens scans start at the wearer's head, so
// their floor lies below the origin and their ceiling above it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "segment.h"

namespace holo {

struct StageDef;

struct FloorOptions {
  double normal_angle = 25;         // deg: candidate points' normals within this of up
  double inlier_normal_angle = 35;  // deg: an inlier's normal within this of the plane's
  double distance = 0.03;           // m: inlier distance
  double angle = 3;                 // deg: how far from horizontal a plane may be
  int iterations = 500;             // RANSAC iterations per plane
  int max_planes = 8;               // horizontal planes tried
  double min_area = 0.5;            // m2: smaller planes are not candidates
  double max_outside = 0.12;        // share of the scan allowed below a floor (above a ceiling)
  double min_height = 1.8;          // m: the ceiling at least this above the floor
  // Where the scan started: the wearer's head (HoloLens: .obj and .room), or unknown.
  enum class Origin { kAuto, kHead, kUnknown } origin = Origin::kAuto;
  // auto: the origin counts as the wearer's head only within this of the
  // scan's footprint; farther, the scan was moved (floor.origin_reach).
  double origin_reach = 1.0;                   // m
  std::optional<double> floor_at, ceiling_at;  // the user's choice: the candidate at this height
  // check: a scan whose floor and furniture tops face down (Y down) stops with an error.
  enum class Orientation { kCheck, kIgnore } orientation = Orientation::kCheck;
};

// Which way the horizontal surfaces face (meshes only: the normals of point
// clouds have no consistent sign). Seen from inside, a floor faces up and so
// do furniture tops; a scan with Y down (mirrored or turned over) shows them
// facing down.
struct Facing {
  bool known = false;
  double floor_down = 0;     // share of the floor's points facing down
  double ceiling_up = -1;    // share of the ceiling's points facing up (-1: no ceiling)
  double interior_down = 0;  // share of the horizontal points between floor and ceiling facing down
  double interior_area = 0;  // m2 of those horizontal points
  double interior_low = -1;  // share of them in the lower half of the room (-1: no ceiling)
  bool upside_down() const {
    // Both ends must agree: a floor alone can look reversed (a corridor seen
    // through a door, a barely seen floor) while the ceiling still faces down.
    const bool ends = floor_down > 0.7 && (ceiling_up < 0 || ceiling_up > 0.7);
    // A scan turned over (rotated, not mirrored) keeps its normals consistent:
    // what gives it away is the furniture, whose tops then face down and hang
    // in the upper half of the room.
    const bool hanging = interior_down > 0.55 && interior_low >= 0 && interior_low < 0.35;
    return known && (ends || (interior_area >= 0.5 && (interior_down > 0.75 || hanging)));
  }
};

// A horizontal plane and what the stage made of it.
struct HorizontalCandidate {
  double level = 0, area = 0;   // height in the aligned frame (m), seen area (m2)
  double below = 0, above = 0;  // share of the scan more than 15 cm below / above it
  std::string role;             // "floor", "ceiling" or ""
  std::string why;              // why it was chosen, or not
};

// Whether the scan's origin is where the wearer's head was.
enum class HeadPrior {
  kHead,       // yes: a HoloLens scan, its origin inside what it saw
  kNotAsked,   // not a HoloLens format, or floor.origin said unknown
  kRecentred,  // read far from zero and recentred: its origin is no one's head
  kOutside,    // the origin lies outside the scanned space: the scan was moved
};

struct FloorOut {
  static constexpr const char* kStage = "floor";
  std::optional<Segment> floor, ceiling;
  std::vector<HorizontalCandidate> candidates;  // every horizontal plane found, lowest first
  HeadPrior prior = HeadPrior::kNotAsked;
  double origin_outside = 0;  // m the origin lies outside the footprint's hull (when measured)
  bool head_at_origin() const { return prior == HeadPrior::kHead; }  // the HoloLens prior used
  Vec3d head = Vec3d::Zero();  // the scan's origin in the aligned frame (the head when used)
  Facing facing;
  // The floor and ceiling as segment labels of the downsampled cloud.
  SegmentLabels labels(size_t points) const;
};

StageDef floor_stage();

}  // namespace holo
