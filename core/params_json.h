// Parameter values as JSON, the same in params files, sessions and report.json:
// {"walls.distance": 0.04, "walls.method": "cgal"} (choices by name).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <string>

#include "params.h"

namespace holo {

// The values that differ from the defaults.
nlohmann::json changed_params_json(const ParamSet& ps);
// Every value.
nlohmann::json all_params_json(const ParamSet& ps);
// Sets each entry of `params` (an object); throws InputError naming `path`
// and the parameter for an unknown id or a bad value.
void read_params_json(const nlohmann::json& params, const std::string& path, ParamSet& ps);

}  // namespace holo
