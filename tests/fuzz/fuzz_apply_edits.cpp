// A layout file's edits applied to a room as the layout stage applies them
// (an L-shaped room of 32 m2 with a door, aligned frame = scan frame): checked
// for reach, then applied. Whatever the edits, the outline stays finite,
// closed and of positive area, or the file is refused with a holo::Error.
#include <cmath>
#include <cstdlib>

#include "fuzz_main.h"
#include "layout/apply_layout_edits.h"
#include "layout/layout_edits.h"

namespace {

holo::EditableOutline l_room() {
  holo::EditableOutline o;
  o.polygon = {{0, 0}, {6, 0}, {6, 3}, {3, 3}, {3, 6}, {0, 6}};
  for (size_t i = 0; i < o.polygon.size(); ++i) {
    holo::OutlineEdge e;
    e.label = "wall-" + std::to_string(i + 1);
    o.edges.push_back(e);
    o.corner_seen.push_back(true);
  }
  o.openings.push_back({"door-1", holo::OpeningKind::kDoor, {1.5, 0}, 0.9, 0, 2.1});
  return o;
}

}  // namespace

void fuzz_one(const std::string& bytes) {
  const auto edits = holo::parse_layout_edits(bytes, "f.json");
  std::vector<holo::PlacedEdit> placed;
  for (const auto& e : edits)
    placed.push_back({e, holo::V2(e.at.x(), e.at.y()), holo::V2(e.to.x(), e.to.y())});
  holo::check_edit_reach(placed, holo::V2(0, 0), holo::V2(6, 6));
  holo::EditableOutline o = l_room();
  const auto results = holo::apply_layout_edits(o, placed);
  if (results.size() != edits.size() || o.polygon.size() < 3 || o.edges.size() != o.polygon.size())
    std::abort();
  for (const holo::V2& q : o.polygon)
    if (!q.allFinite()) std::abort();
  const double area = holo::signed_area(o.polygon);
  if (!std::isfinite(area) || area <= 0) std::abort();
}
