// One storey from a project's runs: each scan's rooms (its run's report.json
// under the batch's OUT/NAME/) placed in the project's frame. Rooms of two
// scans the placement linked (one placed on the other, or through others)
// that cover the same space (the larger part of the smaller one's floor) are
// one room, drawn from the better-seen scan (the larger share of its outline
// on seen walls), the others named as scanning it too; rooms drawn over each
// other whose scans nothing linked are a warning (place one by hand).
// Written as storey.json and a plan, storey.svg (outlines, names, areas).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "polygon2d.h"
#include "project_file.h"

namespace holo {

struct StoreyRoom {
  std::string name;               // "SCAN room-K"
  std::string scan;               // the project's path of the scan it is drawn from
  size_t group = 0;               // the scans linked by placement share one
  Ring outline;                   // project frame (x, z), counter-clockwise
  double area = 0;                // m2
  double seen = 0;                // share of its outline on seen walls
  std::vector<std::string> also;  // the other scans' rooms of the same space
};

struct Storey {
  std::string name;
  double elevation = 0;
  std::vector<StoreyRoom> rooms;
  std::vector<std::string> missing;  // scans with no finished run (or no room) under OUT
  // Rooms drawn over each other whose scans no fit links: one of them wants
  // placing by hand.
  std::vector<std::string> warnings;
};

struct StoreyOptions {
  double same_space = 0.5;  // of the smaller room's floor inside the larger: one room
};

// Reads OUT/NAME/report.json for each of the project's scans (project_tasks' names).
Storey build_storey(const Project& p, const std::string& runs_dir, const StoreyOptions& o = {});
// The share of `a`'s floor inside `b` (a 5 cm raster of a's box).
double overlap_share(const Ring& a, const Ring& b);
nlohmann::json storey_json(const Storey& s);
std::string storey_svg(const Storey& s);

}  // namespace holo
