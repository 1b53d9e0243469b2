// The room's floor polygon from the walls and the footprint: the walls as
// lines in the floor plane, extended until they meet, in a CGAL arrangement;
// the arrangement's cells that the footprint covers make up the room.
#pragma once

#include <string>
#include <vector>

#include "polygon2d.h"

namespace holo {

struct WallLine {
  std::string id;
  V2 point, dir;  // a point on the line and its unit direction, floor plane (x, z)
};

// From ShellOptions; no defaults of their own.
struct RoomPolygonOptions {
  double cell;          // raster of the footprint used to measure cells' cover
  double margin;        // the footprint is grown by this much before measuring
  double min_cover;     // cells covered more than this are inside the room
  double gap_distance;  // footprint edges farther than this from every wall close gaps
};

struct RoomPolygon {
  Ring polygon;                     // counter-clockwise
  std::vector<std::string> labels;  // per edge i -> i+1: a wall id, or gap-N
  size_t cells = 0, cells_kept = 0;
  std::vector<Ring> gaps;  // footprint edges used as gap walls (2 points each)
};

// Throws holo::Error when no closed room comes out.
RoomPolygon room_polygon(const std::vector<WallLine>& walls, const Ring& footprint,
                         const RoomPolygonOptions& o);

}  // namespace holo
