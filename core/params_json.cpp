#include "params_json.h"

#include <nlohmann/json.hpp>

#include <cmath>

#include "error.h"

namespace holo {

using nlohmann::json;

namespace {
json value_json(const ParamDecl& d, double v) {
  return d.is_choice() || std::isnan(v) ? json(d.format(v)) : json(v);
}
}  // namespace

json changed_params_json(const ParamSet& ps) {
  json j = json::object();
  for (const auto& [id, v] : ps.changed()) j[id] = value_json(ps.decl(id), v);
  return j;
}

json all_params_json(const ParamSet& ps) {
  json j = json::object();
  for (const auto& d : ps.decls()) j[d.id] = value_json(d, ps.get(d.id));
  return j;
}

void read_params_json(const json& params, const std::string& path, ParamSet& ps) {
  if (!params.is_object()) throw InputError(path, "params", "expected an object");
  for (const auto& [id, v] : params.items()) {
    try {
      if (v.is_string())
        ps.set_from_string(id, v.get<std::string>());
      else if (v.is_number())
        ps.set(id, v.get<double>());
      else
        throw Error("parameter '" + id + "': expected a number or a name");
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      // A value out of range or an unknown id: a bad parameter value (exit
      // status 1, as on the command line), not an unreadable file.
      throw Error(path + ": " + e.what());
    }
  }
}

}  // namespace holo
