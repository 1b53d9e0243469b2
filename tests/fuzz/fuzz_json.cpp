// A params file, read as `--params` reads it: JSON through read_json_object
// (written to a temporary file: it takes a path), then its "params" object
// into a parameter set of every kind of declaration (real, integer, choice,
// auto). Decisions files and sessions have harnesses of their own.
#include <nlohmann/json.hpp>

#include "fuzz_main.h"
#include "io/json_file.h"
#include "params_json.h"
#include "sample_params.h"

void fuzz_one(const std::string& bytes) {
  const std::string& path = fuzz_file(bytes);
  const nlohmann::json j = holo::read_json_object(path);
  holo::ParamSet ps = sample_params();
  if (j.contains("params")) holo::read_params_json(j["params"], path, ps);
}
