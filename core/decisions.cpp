#include "decisions.h"

#include <nlohmann/json.hpp>

#include "error.h"
#include "io/json_file.h"
#include "pipeline.h"
#include "stages/objects_stage.h"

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

void load_decisions_file(const std::string& path, Pipeline& p) {
  json j = read_json_object(path);
  ObjectDecisions od;
  if (j.contains("objects")) od = parse_object_decisions(j["objects"], path);
  if (j.contains("exclude")) {
    if (!j["exclude"].is_array()) throw InputError(path, "exclude", "expected a list of ids");
    std::set<std::string> ex = p.excluded();
    for (const auto& e : j["exclude"]) {
      if (!e.is_string()) throw InputError(path, "exclude", "expected strings");
      ex.insert(e.get<std::string>());
    }
    p.set_excluded(ex);
  }
  p.set_decisions(od.decisions);
  if (!od.hints.empty()) p.set_object_hints(od.hints);
}

json objects_json(const Pipeline& p) {
  json objs = json::array();
  if (const ObjectsOut* out = p.find<ObjectsOut>())
    for (const RoomObject& o : out->objects) objs.push_back(object_json(p, o));
  return objs;
}

std::string decisions_json(const Pipeline& p) {
  json j = {{"scan", p.inputs().scan_path},
            {"exclude", std::vector<std::string>(p.excluded().begin(), p.excluded().end())},
            {"objects", objects_json(p)}};
  return j.dump(2) + "\n";
}

}  // namespace holo
