// A technician's corrections of the room's outline, kept as a layer over the
// automatic one: applied in order at the end of the layout stage, so the
// shell, interior, objects, meshes and final stages follow them, and a change
// of an earlier parameter keeps them (an edit that no longer fits the new
// outline is skipped with a warning). Edits name what they change by where it
// is (scan frame x, z in metres, as the editor's pick readout gives them):
// the corner or wall nearest that point, within half a metre, not by a number
// that a new run may give to something else.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace holo {

struct LayoutEdit {
  enum class Op {
    kMoveCorner,     // the corner nearest `at` goes to `to`
    kInsertCorner,   // a corner on the wall nearest `at`, where `at` projects onto it
    kDeleteCorner,   // the corner nearest `at` goes (its neighbours joined straight)
    kMoveWall,       // the wall nearest `at` moves `by` metres outwards (negative: inwards),
                     // its neighbours stretched along their own lines
    kDeleteWall,     // the wall nearest `at` goes: its neighbours extended until they meet
    kAddOpening,     // a door or window centred at `at` on the nearest wall
    kRemoveOpening,  // the opening centred nearest `at` (or, with `id` set, that opening)
    kDrawWall,       // a wall along the line from `at` to `to`, carried on to the outline
                     // both ways: the outline is cut along it and the larger part kept
    kEditOpening,    // the opening centred nearest `at` moves to `to` (on the nearest
                     // wall) with `width`, `sill` and `head`
    kSetWallLength,  // the wall nearest `at` becomes `by` metres long: its end (the corner
                     // after it, in the outline's order) slides along its line and the
                     // next wall moves parallel to itself to meet it there
  };
  Op op = Op::kMoveCorner;
  Eigen::Vector2d at{0, 0}, to{0, 0};        // scan frame (x, z), m
  double by = 0;                             // m (set_wall_length: the length, "length")
  bool door = true;                          // add_opening: door or window
  double width = 0.9, sill = 0, head = 2.1;  // add_opening, edit_opening
  std::string id;                            // remove_opening
  bool operator==(const LayoutEdit&) const = default;
};

// "move_corner", "insert_corner", ... as the JSON names them.
const char* layout_edit_name(LayoutEdit::Op op);

// {"layout_edits": [{"op": "move_wall", "at": [x, z], "by": 0.3}, ...]}: a
// layout file (`run --layout`) or a session. Throws InputError naming the
// file and the entry for a malformed one.
std::vector<LayoutEdit> parse_layout_edits(const std::string& text, const std::string& path);
std::vector<LayoutEdit> load_layout_edits_file(const std::string& path);
std::string layout_edits_json(const std::vector<LayoutEdit>& edits);
// One edit as an element of that list, compact, on one line (the editor's journal).
std::string layout_edit_json_line(const LayoutEdit& e);

}  // namespace holo
