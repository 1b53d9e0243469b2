// objects: the interior points clustered into objects, each classified pillar,
// furniture or clutter with a suggested decision. Ids follow objects across
// re-runs.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

#include "geometry.h"
#include "pipeline_inputs.h"

namespace holo {

class Pipeline;
struct StageDef;

struct ObjectsOptions {
  double tolerance = 0.1;       // m: closer points belong to the same object
  int min_points = 30;          // smaller clusters are noise
  double touch = 0.25;          // m: this close to the floor (ceiling) touches it
  double pillar_width = 1.2;    // m: floor-to-ceiling objects narrower are pillars
  double clutter_size = 0.3;    // m: smaller in every direction is clutter
  double match_distance = 0.5;  // m: an object keeps an earlier one's id this close
};

enum class ObjectKind { kPillar, kFurniture, kClutter };
const char* kind_name(ObjectKind k);  // pillar | furniture | clutter
// "pillar", "furniture" or "clutter"; throws holo::Error naming the word otherwise.
ObjectKind parse_object_kind(const std::string& word);

struct RoomObject {
  std::string id;  // object-N, kept across re-runs while the object exists
  ObjectKind kind = ObjectKind::kFurniture;
  Decision suggestion = Decision::kDiscard;
  std::vector<uint32_t> points;  // indices into DownsampleOut::cloud
  Vec3d centroid{0, 0, 0};       // aligned frame
  Box3 box;                      // aligned frame
  double height = 0, width = 0;  // vertical extent; largest horizontal extent, m
  bool touches_floor = false, touches_ceiling = false;
};

struct ObjectsOut {
  static constexpr const char* kStage = "objects";
  std::vector<RoomObject> objects;
  std::vector<ObjectHint> hints_used;  // the inputs' object hints this run was given
  std::vector<ObjectHint> known;       // every object id given so far, where it was (aligned)
  const RoomObject* find(const std::string& id) const;
};

StageDef objects_stage();

// The decision in force for an object: the final model's, else the user's,
// else the suggestion. What report.json, decisions.json, the panels and the
// viewport all show.
Decision decision_of(const Pipeline& p, const RoomObject& o);

// An object's centre and box in the scan frame (the box axis-aligned there).
ObjectHint object_in_scan_frame(const Pipeline& p, const RoomObject& o);
// Id, kind, decision, suggestion, centre, box and points: an object as
// report.json, decisions.json and sessions write it.
nlohmann::json object_json(const Pipeline& p, const RoomObject& o);

}  // namespace holo
