// The decisions file: per-object keep / discard and the segments excluded from
// the shell. `holorecon run` writes the decisions it used to DIR/decisions.json;
// the same file read back (or a GUI session) gives the same model.
#pragma once

#include <string>

#include "pipeline_data.h"

namespace holo {

class Pipeline;

// The decision in force for an object: the final model's, else the user's,
// else the suggestion. What report.json, decisions.json, the panels and the
// viewport all show.
std::string decision_of(const Pipeline& p, const RoomObject& o);

// An object's centre and box in the scan frame (the box axis-aligned there).
ObjectHint object_in_scan_frame(const PipelineData& d, const RoomObject& o);

// {"exclude": [...], "objects": [{"id": "object-1", "decision": "keep", "centroid": [..],
//   "bbox_min": [..], "bbox_max": [..]}, ...]}; "objects" may also be {"object-1": "keep"}.
// Throws InputError naming the file and the entry.
void load_decisions_file(const std::string& path, Pipeline& p);

std::string decisions_json(const Pipeline& p);

}  // namespace holo
