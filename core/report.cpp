#include "report.h"

#include <nlohmann/json.hpp>

#include "error.h"
#include "io/json_file.h"
#include "params_json.h"
#include "pipeline.h"
#include "stages/stage.h"

namespace holo {

using nlohmann::json;

std::string report_json(const Pipeline& p) {
  json j;
  j["input"] = {{"path", p.inputs().scan_path}};
  for (int i = 0; i < p.valid_count(); ++i)
    if (const auto& report = Pipeline::stages()[size_t(i)].report) report(p, j);
  const auto& ex = p.excluded();
  j["excluded"] = json(std::vector<std::string>(ex.begin(), ex.end()));
  j["stages_done"] = json::array();
  j["timings_ms"] = json::object();
  for (int i = 0; i < p.valid_count(); ++i) {
    j["stages_done"].push_back(Pipeline::stage_id(i));
    j["timings_ms"][Pipeline::stage_id(i)] = p.time_ms(i);
  }
  j["warnings"] = json::array();
  for (const auto& w : warning_lines(p)) j["warnings"].push_back(w);
  j["params"] = all_params_json(p.params());
  return j.dump(2) + "\n";
}

std::vector<std::string> warning_lines(const Pipeline& p) {
  std::vector<std::string> out;
  for (const auto& [stage, list] : p.data().warnings)
    for (const auto& w : list) out.push_back(stage + ": " + w);
  return out;
}

std::vector<SummaryLine> summary_lines(const Pipeline& p) {
  std::vector<SummaryLine> lines;
  for (int i = 0; i < p.valid_count(); ++i)
    if (const auto& summary = Pipeline::stages()[size_t(i)].summary) summary(p, lines);
  return lines;
}

void load_params_file(const std::string& path, Pipeline& p) {
  json j = read_json_object(path);
  ParamSet ps = p.params();
  for (const auto& [key, v] : j.items()) {
    if (key == "params") {
      read_params_json(v, path, ps);
    } else if (key == "exclude") {
      if (!v.is_array()) throw InputError(path, "", "\"exclude\" must be a list of segment ids");
      std::set<std::string> ids;
      for (const auto& e : v) {
        if (!e.is_string()) throw InputError(path, "", "\"exclude\" must hold strings");
        ids.insert(e.get<std::string>());
      }
      p.set_excluded(ids);
    } else if (key.find('.') != std::string::npos) {
      read_params_json(json{{key, v}}, path, ps);
    }
    // Other keys (camera, decisions, scan...) belong to sessions and later stages.
  }
  p.set_params(ps);
}

std::string params_json(const Pipeline& p) {
  json j = {{"params", changed_params_json(p.params())},
            {"exclude", std::vector<std::string>(p.excluded().begin(), p.excluded().end())}};
  return j.dump(2) + "\n";
}

}  // namespace holo
