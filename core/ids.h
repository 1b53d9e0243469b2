// The ids a user sees and scripts name: floor, ceiling, wall-N, gap-N,
// edit-N, door-N, window-N, object-N, room-N. Made here and read back here
// only: everywhere else a kind is a type (EdgeKind, OpeningKind), and this
// is where a name given as text (a mesh group, a script's word) is told.
#pragma once

#include <string>
#include <string_view>

namespace holo {

enum class IdKind {
  kFloor,
  kCeiling,
  kWall,    // wall-N: a detected wall, or one the layout saw from above
  kGap,     // gap-N: an outline edge along which no wall was seen
  kEdit,    // edit-N: an outline edge a technician's edit made
  kDoor,    // door-N
  kWindow,  // window-N
  kObject,  // object-N: furniture or a pillar
  kRoom,    // room-N
  kOther,
};

// "wall-3" for (kWall, 3); "floor" and "ceiling" take no number.
std::string make_id(IdKind kind, size_t number);
IdKind id_kind(std::string_view id);
// The N of a numbered id; 0 for none (never negative).
int id_number(std::string_view id);

}  // namespace holo
