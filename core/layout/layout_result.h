// What the layout finds, as its stage's output and the technician's edits
// carry it: the outline's edges with what each is, the rooms, the openings.
#pragma once

#include <string>
#include <vector>

#include "polygon2d.h"

namespace holo {

// What an edge of the outline stands on.
enum class EdgeKind {
  kWall,   // a wall was seen along it (wall-N)
  kGap,    // no wall was seen: the layout's inference across an unseen side (gap-N)
  kDrawn,  // a technician's edit made it (edit-N)
};

struct OutlineEdge {
  std::string label;  // wall-N, gap-N or edit-N
  EdgeKind kind = EdgeKind::kGap;
  double seen = 0;  // share of its length where a wall was seen
};

inline std::vector<std::string> edge_labels(const std::vector<OutlineEdge>& edges) {
  std::vector<std::string> out;
  for (const OutlineEdge& e : edges) out.push_back(e.label);
  return out;
}

enum class OpeningKind { kDoor, kWindow };

// A door or window in a wall of the outline.
struct Opening {
  std::string id;  // door-N | window-N
  OpeningKind kind = OpeningKind::kDoor;
  std::string wall;              // the outline edge's label
  size_t edge = 0;               // index of the outline edge
  double offset = 0, width = 0;  // m along the edge from its first corner
  double sill = 0, head = 0;     // m above the floor
  bool door() const { return kind == OpeningKind::kDoor; }
};

// A room the layout found; the first is the one the shell closes.
struct LayoutRoom {
  std::string id;  // room-1, room-2, ...
  Ring polygon;    // counter-clockwise, aligned (x, z)
  double area = 0;
};

}  // namespace holo
