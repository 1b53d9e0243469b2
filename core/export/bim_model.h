// The room as a building model: the final layout's spaces, walls, slabs,
// openings and kept objects as plain data, what the IFC writer (a module:
// libholorecon_ifc.so, export/ifc_module.h) turns into IFC4 entities. Made
// from a pipeline run by make_bim_model (export/pipeline_exports.h).
//
// Coordinates are IFC's: metres, Z up; (X, Y) are the floor plan's (aligned
// x, -z: floor_plan.h), Z is height above the floor. The storey stands at the
// floor's height in the aligned frame (`elevation`), so the model and the
// floor plan share one frame: walls along the axes, as the align stage laid them.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry.h"
#include "layout/layout_result.h"
#include "polygon2d.h"

namespace holo {

struct BimSpace {
  std::string id;  // room-N
  Ring outline;    // counter-clockwise in plan (X, Y)
  double height = 0;
  double area = 0, perimeter = 0, volume = 0;  // m2, m, m3: the report's
};

// A wall on one outline edge: its inner face is the scanned one, a -> b with
// the room on its left; the body grows outwards by `thickness`.
struct BimWall {
  std::string id;     // unique in the model: the label, "wall-2 (2)" for its second edge
  std::string label;  // the edge's: wall-N, gap-N (not seen) or edit-N
  EdgeKind kind = EdgeKind::kWall;
  double seen = 0;        // share of its length where the scan saw a wall
  V2 a, b;                // the inner face's ends (the wall's axis as drawn)
  Ring body;              // its footprint: a, b, then the outer face's ends
  double height = 0;      // floor to ceiling
  double thickness = 0;   // m outwards
  bool measured = false;  // thickness measured to its far face, seen from the other side
  double length() const { return (b - a).norm(); }
};

struct BimOpening {
  std::string id;  // door-N | window-N
  bool door = false;
  size_t wall = 0;               // index into BimModel::walls
  double offset = 0, width = 0;  // m along the wall from its a
  double sill = 0, head = 0;     // m above the floor
};

// A floor or ceiling slab: the outline extruded from `base` up by `thickness`.
struct BimSlab {
  std::string id;  // floor | ceiling
  Ring outline;
  double base = 0, thickness = 0;
};

// A kept interior object with its mesh (IfcColumn for a pillar, else
// IfcFurnishingElement).
struct BimObject {
  std::string id;  // object-N
  bool pillar = false;
  std::vector<Vec3d> vertices;  // IFC coordinates
  std::vector<std::array<uint32_t, 3>> triangles;
};

struct BimModel {
  std::string name;              // the scan's file name
  std::string file_name;         // what the STEP header names (the exported file's name)
  std::string timestamp;         // ISO 8601 in the STEP header: see bim_timestamp
  std::string seed;              // the scan's fingerprint: every GlobalId derives from it
  double elevation = 0;          // the floor's height in the aligned frame, m
  std::vector<BimSpace> spaces;  // the room the shell closes first
  std::vector<BimWall> walls;    // the first space's, one per outline edge, in order
  std::vector<BimOpening> openings;
  std::vector<BimSlab> slabs;
  std::vector<BimObject> objects;
};

// An IFC GlobalId (22 characters of IFC's base 64) for element `id` of the
// model whose seed is `seed`: the same pair gives the same id on every run,
// so a re-export keeps the ids of what did not change.
std::string ifc_global_id(const std::string& seed, const std::string& id);
// The scan's fingerprint (content_seed, import.h) as 16 hex digits.
std::string scan_seed(uint64_t content_seed);
// When the model was made, for the STEP header: SOURCE_DATE_EPOCH's time when
// set, else the scan file's modification time (the same scan exports the same
// bytes), else the epoch. UTC, "YYYY-MM-DDTHH:MM:SS".
std::string bim_timestamp(const std::string& scan_path);

// The walls of a room outline (counter-clockwise in plan): one per edge, edge
// i `thickness[i]` thick, mitred at the corners with their neighbours so that
// the bodies meet without gaps or overlap (a butt end where a corner is too
// sharp to mitre).
std::vector<BimWall> bim_walls(const Ring& outline, double height,
                               const std::vector<double>& thickness);

}  // namespace holo
