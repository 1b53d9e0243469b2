#include "decisions.h"

#include <nlohmann/json.hpp>

#include "error.h"
#include "import/import.h"
#include "io/json_file.h"
#include "pipeline.h"

namespace holo {

using nlohmann::json;

ObjectHint object_in_scan_frame(const PipelineData& d, const RoomObject& o) {
  ObjectHint h;
  h.id = o.id;
  h.centroid = d.to_scan(o.centroid);
  Box3 b;
  const Eigen::Matrix3f back = d.to_aligned.transpose().cast<float>();
  for (uint32_t i : o.points) b.extend(back * d.down.positions[i]);
  h.bbox_min = b.min.cast<double>();
  h.bbox_max = b.max.cast<double>();
  return h;
}

std::string decision_of(const Pipeline& p, const RoomObject& o) {
  const PipelineData& d = p.data();
  if (p.done(Pipeline::stage_index("final")) && d.decisions.count(o.id))
    return d.decisions.at(o.id);
  if (p.decisions().count(o.id)) return p.decisions().at(o.id);
  return o.suggestion;
}

namespace {
Vec3d vec3(const json& j, const std::string& path, const std::string& what) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    throw InputError(path, what, "expected [x, y, z]");
  return Vec3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}
}  // namespace

void load_decisions_file(const std::string& path, Pipeline& p) {
  json j = read_json_object(path);
  std::map<std::string, std::string> decisions;
  std::vector<ObjectHint> hints;
  auto decision = [&](const std::string& id, const json& v) {
    if (!v.is_string() || (v != "keep" && v != "discard"))
      throw InputError(path, "object " + id, "decision must be \"keep\" or \"discard\"");
    decisions[id] = v.get<std::string>();
  };
  if (j.contains("objects")) {
    const json& o = j["objects"];
    if (o.is_object()) {
      for (const auto& [id, v] : o.items()) decision(id, v);
    } else if (o.is_array()) {
      for (size_t k = 0; k < o.size(); ++k) {
        const json& e = o[k];
        const std::string where = "objects[" + std::to_string(k) + "]";
        if (!e.is_object() || !e.contains("id") || !e["id"].is_string())
          throw InputError(path, where, "expected {\"id\": ..., \"decision\": ...}");
        const std::string id = e["id"];
        if (e.contains("decision")) decision(id, e["decision"]);
        if (e.contains("centroid")) {
          ObjectHint h;
          h.id = id;
          h.centroid = vec3(e["centroid"], path, where + ".centroid");
          if (e.contains("bbox_min")) h.bbox_min = vec3(e["bbox_min"], path, where + ".bbox_min");
          if (e.contains("bbox_max")) h.bbox_max = vec3(e["bbox_max"], path, where + ".bbox_max");
          hints.push_back(h);
        }
      }
    } else {
      throw InputError(path, "objects", "expected a list or an object");
    }
  }
  if (j.contains("exclude")) {
    if (!j["exclude"].is_array()) throw InputError(path, "exclude", "expected a list of ids");
    std::set<std::string> ex = p.excluded();
    for (const auto& e : j["exclude"]) {
      if (!e.is_string()) throw InputError(path, "exclude", "expected strings");
      ex.insert(e.get<std::string>());
    }
    p.set_excluded(ex);
  }
  try {
    p.set_decisions(decisions);
  } catch (const Error& e) {
    throw InputError(path, "", e.what());
  }
  if (!hints.empty()) p.set_object_hints(hints);
}

std::string decisions_json(const Pipeline& p) {
  const PipelineData& d = p.data();
  json objs = json::array();
  for (const RoomObject& o : d.objects) {
    const ObjectHint h = object_in_scan_frame(d, o);
    const std::string dec = decision_of(p, o);
    objs.push_back({{"id", o.id},
                    {"decision", dec},
                    {"kind", o.kind},
                    {"suggested", o.suggestion},
                    {"centroid", {h.centroid.x(), h.centroid.y(), h.centroid.z()}},
                    {"bbox_min", {h.bbox_min.x(), h.bbox_min.y(), h.bbox_min.z()}},
                    {"bbox_max", {h.bbox_max.x(), h.bbox_max.y(), h.bbox_max.z()}}});
  }
  json j = {{"scan", d.scan_path},
            {"exclude", std::vector<std::string>(p.excluded().begin(), p.excluded().end())},
            {"objects", objs}};
  return j.dump(2) + "\n";
}

}  // namespace holo
