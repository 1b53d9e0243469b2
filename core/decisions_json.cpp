// Reading the objects of a decisions file (or a session): JSON in, ids,
// decisions and position hints out. Apart from decisions.cpp so that the
// readers library (and its fuzz harness) has it without the pipeline.
#include <nlohmann/json.hpp>

#include <set>

#include "decisions.h"
#include "error.h"
#include "ids.h"

namespace holo {

using nlohmann::json;

namespace {

Vec3d vec3(const json& j, const std::string& path, const std::string& what) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    throw InputError(path, what, "expected [x, y, z]");
  return Vec3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

Decision decision(const std::string& path, const std::string& id, const json& v) {
  try {
    if (v.is_string()) return parse_decision(v.get<std::string>());
  } catch (const Error&) {
  }
  throw InputError(path, "object " + id, "decision must be \"keep\" or \"discard\"");
}

void parse_entry(const json& e, const std::string& path, const std::string& where,
                 ObjectDecisions& out) {
  if (!e.is_object() || !e.contains("id") || !e["id"].is_string())
    throw InputError(path, where, "expected {\"id\": ..., \"decision\": ...}");
  const std::string id = e["id"];
  if (e.contains("decision")) out.decisions[id] = decision(path, id, e["decision"]);
  if (!e.contains("centroid")) return;
  ObjectHint h;
  h.id = id;
  h.centroid = vec3(e["centroid"], path, where + ".centroid");
  if (e.contains("bbox_min")) h.bbox_min = vec3(e["bbox_min"], path, where + ".bbox_min");
  if (e.contains("bbox_max")) h.bbox_max = vec3(e["bbox_max"], path, where + ".bbox_max");
  out.hints.push_back(h);
}

}  // namespace

ObjectDecisions parse_object_decisions(const json& o, const std::string& path) {
  ObjectDecisions out;
  if (o.is_object()) {
    for (const auto& [id, v] : o.items()) out.decisions[id] = decision(path, id, v);
  } else if (o.is_array()) {
    for (size_t k = 0; k < o.size(); ++k)
      parse_entry(o[k], path, "objects[" + std::to_string(k) + "]", out);
  } else {
    throw InputError(path, "objects", "expected a list or an object");
  }
  return out;
}

std::vector<WallHint> parse_wall_hints(const json& walls, const std::string& path) {
  if (!walls.is_array()) throw InputError(path, "walls", "expected a list");
  std::vector<WallHint> out;
  std::set<std::string> ids;
  for (size_t k = 0; k < walls.size(); ++k) {
    const json& e = walls[k];
    const std::string where = "walls[" + std::to_string(k) + "]";
    if (!e.is_object() || !e.contains("id") || !e["id"].is_string() ||
        id_kind(e["id"].get<std::string>()) != IdKind::kWall ||
        id_number(e["id"].get<std::string>()) <= 0 || !e.contains("start") || !e.contains("end"))
      throw InputError(path, where,
                       "expected {\"id\": \"wall-N\", \"start\": [..], \"end\": [..]}");
    WallHint h{e["id"], vec3(e["start"], path, where + ".start"),
               vec3(e["end"], path, where + ".end")};
    if (!h.start.allFinite() || !h.end.allFinite() || h.start.cwiseAbs().maxCoeff() > 1e7 ||
        h.end.cwiseAbs().maxCoeff() > 1e7)
      throw InputError(path, where, "expected finite coordinates within 1e7 m");
    if (!ids.insert(h.id).second) throw InputError(path, where, h.id + " is given twice");
    out.push_back(std::move(h));
  }
  return out;
}

json wall_hints_json(const std::vector<WallHint>& walls) {
  json a = json::array();
  for (const WallHint& h : walls)
    a.push_back({{"id", h.id},
                 {"start", {h.start.x(), h.start.y(), h.start.z()}},
                 {"end", {h.end.x(), h.end.y(), h.end.z()}}});
  return a;
}

}  // namespace holo
