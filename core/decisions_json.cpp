// Reading the objects of a decisions file (or a session): JSON in, ids,
// decisions and position hints out. Apart from decisions.cpp so that the
// readers library (and its fuzz harness) has it without the pipeline.
#include <nlohmann/json.hpp>

#include "decisions.h"
#include "error.h"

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

}  // namespace holo
