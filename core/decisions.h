// The decisions file: per-object keep / discard and the segments excluded from
// the shell. `holorecon run` writes the decisions it used to DIR/decisions.json;
// the same file read back (or a GUI session) gives the same model.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "pipeline_inputs.h"

namespace holo {

class Pipeline;

// {"exclude": [...], "objects": [{"id": "object-1", "decision": "keep", "centroid": [..],
//   "bbox_min": [..], "bbox_max": [..]}, ...], "walls": [...]}; "objects" may also be
// {"object-1": "keep"}; "walls" says where each wall id was, so that an excluded
// wall stays the one meant when the parameters differ.
// Throws InputError naming the file and the entry.
void load_decisions_file(const std::string& path, Pipeline& p);

// The objects of a decisions file or a session: decisions and where the objects were.
struct ObjectDecisions {
  std::map<std::string, Decision> decisions;
  std::vector<ObjectHint> hints;
};
ObjectDecisions parse_object_decisions(const nlohmann::json& objects, const std::string& path);

// The "walls" list of a decisions file or a session: [{"id": "wall-N", "start":
// [x, y, z], "end": [x, y, z]}, ...] (scan frame, wall_ids.h). Throws
// InputError naming the file and the entry (a wall id twice, a non-finite end).
std::vector<WallHint> parse_wall_hints(const nlohmann::json& walls, const std::string& path);
nlohmann::json wall_hints_json(const std::vector<WallHint>& walls);

std::string decisions_json(const Pipeline& p);
// The "objects" list of decisions.json (and of sessions): id, decision, kind,
// suggestion, centre and box in the scan frame.
nlohmann::json objects_json(const Pipeline& p);

}  // namespace holo
