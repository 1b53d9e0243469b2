#include "decisions.h"

#include <nlohmann/json.hpp>

#include "error.h"
#include "io/json_file.h"
#include "pipeline.h"
#include "stages/objects_stage.h"
#include "stages/walls_stage.h"

namespace holo {

using nlohmann::json;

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
  if (j.contains("walls")) p.set_wall_hints(parse_wall_hints(j["walls"], path));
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
  if (const WallsOut* w = p.find<WallsOut>()) j["walls"] = wall_hints_json(w->known);
  return j.dump(2) + "\n";
}

}  // namespace holo
